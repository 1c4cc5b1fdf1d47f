# The Python module penner_parameterization (pybind11, Debian's pybind11-dev; manual, section
# PennerPython), linked with the compiled library like the tool. NO_EXTRAS: no link-time optimization
# of the module's one unit, whose link would then take as long as its compile.
find_package(nlohmann_json 3 REQUIRED)
pybind11_add_module(penner_parameterization MODULE NO_EXTRAS penner_parameterization_module.cpp)
target_link_libraries(penner_parameterization PRIVATE ${PENNER_LIBRARY} Penner_parameterization_warnings
                      nlohmann_json::nlohmann_json)

# cmake --install: into the site-packages of that Python under the install prefix
# (<prefix>/lib/python3.X/site-packages), which PYTHONPATH then names
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c
                "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
                OUTPUT_VARIABLE penner_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CGAL_PENNER_PYTHON_INSTALL_DIR ${penner_python_site} CACHE STRING
    "where cmake --install puts the Python module, relative to the install prefix")
install(TARGETS penner_parameterization LIBRARY DESTINATION ${CGAL_PENNER_PYTHON_INSTALL_DIR})
