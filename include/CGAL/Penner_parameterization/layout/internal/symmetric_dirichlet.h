// Copyright (c) 2026 The CGAL Penner_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_SYMMETRIC_DIRICHLET_H
#define CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_SYMMETRIC_DIRICHLET_H

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Penner_parameterization {
namespace internal {

/// One face of the post-optimization energy (paper appendix D, eq. 18): the gradients of its
/// barycentric coordinates in a frame of its 3D plane, its share of the surface area and its
/// orientation target. The Jacobian of the uv map is J = U G, with U = [u0 u1 u2; v0 v1 v2];
/// the face's variables are ordered (u0, u1, u2, v0, v1, v2).
struct Uv_energy_face
{
  double gradient[3][2] = {{0., 0.}, {0., 0.}, {0., 0.}};
  double weight = 0.; ///< area / total area (0 for a face with no 3D area: left out)
  /// the orientation target of J (row-major 2x2): the rotation that takes the face's cross-field
  /// direction to the nearest axis (Bommes et al. 2009's orientation energy), isometric in scale
  double target[4] = {1., 0., 0., 1.};
};

/// the barycentric gradients of the 3D triangle (p0, p1, p2) in the frame x = p1 - p0, y = n × x,
/// scaled by `scale` (lengths are divided by it); returns twice the unscaled area
inline double set_face_rest_shape(Uv_energy_face& face, const double p[3][3], double scale)
{
  const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2], cz = e1[0] * e2[1] - e1[1] * e2[0];
  const double twice_area = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (!(twice_area > 0.) || !(l1 > 0.)) return 0.;
  const double q[3][2] = {{0., 0.}, {l1 / scale, 0.},
                          {(e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l1 / scale, twice_area / l1 / scale}};
  const double twice_scaled_area = q[1][0] * q[2][1];
  // grad phi_i = perp(q_{i+2} - q_{i+1}) / (2 A), perp(x, y) = (-y, x)
  for (int i = 0; i < 3; ++i) {
    const double* a = q[(i + 1) % 3];
    const double* b = q[(i + 2) % 3];
    face.gradient[i][0] = -(b[1] - a[1]) / twice_scaled_area;
    face.gradient[i][1] = (b[0] - a[0]) / twice_scaled_area;
  }
  return twice_area;
}

/// J (row-major: j00, j01, j10, j11) of the face for the corner values x = (u0, u1, u2, v0, v1, v2)
inline Eigen::Vector4d face_jacobian(const Uv_energy_face& face, const double x[6])
{
  Eigen::Vector4d j = Eigen::Vector4d::Zero();
  for (int i = 0; i < 3; ++i) {
    j[0] += x[i] * face.gradient[i][0];
    j[1] += x[i] * face.gradient[i][1];
    j[2] += x[3 + i] * face.gradient[i][0];
    j[3] += x[3 + i] * face.gradient[i][1];
  }
  return j;
}

/// d vec(J) / d x (4 x 6)
inline Eigen::Matrix<double, 4, 6> face_jacobian_map(const Uv_energy_face& face)
{
  Eigen::Matrix<double, 4, 6> b = Eigen::Matrix<double, 4, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    b(0, i) = face.gradient[i][0];
    b(1, i) = face.gradient[i][1];
    b(2, 3 + i) = face.gradient[i][0];
    b(3, 3 + i) = face.gradient[i][1];
  }
  return b;
}

/// The weights and norm of eq. 18.
struct Uv_energy_weights
{
  double symmetric_dirichlet = 1e-3;
  double orientation = 1.;
  int norm = 2; ///< p: the symmetric Dirichlet term is sum_f weight_f e_f^p
  /// the conformal (MIPS) term sum_f weight_f c_f, c = |J|^2 / det J = σ1/σ2 + σ2/σ1 >= 2: the
  /// anisotropy alone, blind to scale (0: off, the paper's eq. 18)
  double conformal = 0.;
};

/// the conformal distortion c = |J|^2 / det J of a 2x2 Jacobian, with its gradient and Hessian
/// with respect to vec(J) when asked; +infinity when det(J) <= 0
inline double conformal_distortion(const Eigen::Vector4d& j, Eigen::Vector4d* gradient = nullptr,
                                   Eigen::Matrix4d* hessian = nullptr)
{
  const double det = j[0] * j[3] - j[1] * j[2];
  if (!(det > 0.)) return std::numeric_limits<double>::infinity();
  const double frobenius = j.squaredNorm();
  const Eigen::Vector4d ddet(j[3], -j[2], -j[1], j[0]);
  if (gradient) *gradient = 2 / det * j - frobenius / (det * det) * ddet;
  if (hessian) {
    Eigen::Matrix4d hdet = Eigen::Matrix4d::Zero();
    hdet(0, 3) = hdet(3, 0) = 1.;
    hdet(1, 2) = hdet(2, 1) = -1.;
    *hessian = 2 / det * Eigen::Matrix4d::Identity() - 2 / (det * det) * (j * ddet.transpose() + ddet * j.transpose()) +
               2 * frobenius / (det * det * det) * ddet * ddet.transpose() - frobenius / (det * det) * hdet;
  }
  return frobenius / det;
}

/// symmetric Dirichlet energy e = |J|^2 + |J^-1|^2 = |J|^2 (1 + det^-2) of a 2x2 Jacobian, with its
/// gradient and Hessian with respect to vec(J) when asked; +infinity when det(J) <= 0
inline double symmetric_dirichlet(const Eigen::Vector4d& j, Eigen::Vector4d* gradient = nullptr,
                                  Eigen::Matrix4d* hessian = nullptr)
{
  const double det = j[0] * j[3] - j[1] * j[2];
  if (!(det > 0.)) return std::numeric_limits<double>::infinity();
  const double frobenius = j.squaredNorm();
  const double inv2 = 1. / (det * det), inv3 = inv2 / det;
  const Eigen::Vector4d ddet(j[3], -j[2], -j[1], j[0]);
  if (gradient) *gradient = 2 * (1 + inv2) * j - 2 * frobenius * inv3 * ddet;
  if (hessian) {
    Eigen::Matrix4d hdet = Eigen::Matrix4d::Zero();
    hdet(0, 3) = hdet(3, 0) = 1.;
    hdet(1, 2) = hdet(2, 1) = -1.;
    *hessian = 2 * (1 + inv2) * Eigen::Matrix4d::Identity() - 4 * inv3 * (j * ddet.transpose() + ddet * j.transpose()) +
               frobenius * (6 * inv2 * inv2 * ddet * ddet.transpose() - 2 * inv3 * hdet);
  }
  return frobenius * (1 + inv2);
}

/// The projection to positive semidefinite of the Hessian `h`, with respect to vec(J), of an energy
/// Ψ(|J|², det J), given `plus` = 2 Ψ_|J|² + Ψ_det and `minus` = 2 Ψ_|J|² − Ψ_det at J (Ψ_x = dΨ/dx,
/// the eigenvalues of the two modes below, computed by the caller from its scalars): its negative eigenvalues
/// clamped to 0, in closed form. With g = d det / d vec(J) and D = d² det / d vec(J)²
/// (D j = g, D g = j, D² = I), the plane S of j and g is invariant under h, and on its orthogonal
/// complement h = 2 Ψ_|J|² I + Ψ_det D. So the eigenvectors of D (eigenvalue +1: d = a, c = -b; -1:
/// d = -a, c = b, for J = [a b; c d]) split into j + g and j - g, which span S, and the two vectors
/// orthogonal to them, which are eigenvectors of h with the eigenvalues 2 Ψ_|J|² ± Ψ_det (the twist
/// and flip modes of Smith et al. 2019, "Analytic eigensystems for isotropic distortion energies").
/// Those two come from the scalars, not from `h`: on a nearly degenerate face they are many orders
/// below its largest entries, whose rounding would swamp them. Only a 2 x 2 block on S is left.
/// Eigen's 4 x 4 eigensolver, used before, took a tenth of the optimization of CGAL's elephant.
inline Eigen::Matrix4d project_isotropic_hessian(const Eigen::Matrix4d& h, const Eigen::Vector4d& j, double plus, double minus)
{
  const double r = std::sqrt(0.5);
  auto unit = [](double x, double y, double& cx, double& cy) {
    const double n = std::sqrt(x * x + y * y);
    if (n > 0.) {
      cx = x / n;
      cy = y / n;
    } else { // j - g = 0 (J a similarity): any direction of its eigenspace
      cx = 1.;
      cy = 0.;
    }
  };
  double s1, t1, s2, t2;
  unit(j[0] + j[3], j[1] - j[2], s1, t1); // j + g in the basis (1, 0, 0, 1) / √2, (0, 1, -1, 0) / √2
  unit(j[0] - j[3], j[1] + j[2], s2, t2); // j - g in the basis (1, 0, 0, -1) / √2, (0, 1, 1, 0) / √2
  Eigen::Matrix4d q;
  q.col(0) << r * s1, r * t1, -r * t1, r * s1;   // along j + g
  q.col(1) << -r * t1, r * s1, -r * s1, -r * t1; // its +1 complement: an eigenvector
  q.col(2) << r * s2, r * t2, r * t2, -r * s2;   // along j - g
  q.col(3) << -r * t2, r * s2, r * s2, r * t2;   // its -1 complement: an eigenvector
  const Eigen::Matrix4d m = q.transpose() * h * q;
  // the block on S, [m00 m02; m02 m22]
  const double mean = 0.5 * (m(0, 0) + m(2, 2)), half = 0.5 * (m(0, 0) - m(2, 2)), off = 0.5 * (m(0, 2) + m(2, 0));
  const double radius = std::sqrt(half * half + off * off);
  const double high = mean + radius, low = mean - radius;
  // the eigenvector of `high`: (cos, sin) of half the angle of (half, off)
  const double angle = 0.5 * std::atan2(off, half);
  const Eigen::Vector4d v_high = std::cos(angle) * q.col(0) + std::sin(angle) * q.col(2);
  const Eigen::Vector4d v_low = -std::sin(angle) * q.col(0) + std::cos(angle) * q.col(2);
  Eigen::Matrix4d projected = Eigen::Matrix4d::Zero();
  if (high > 0.) projected += high * v_high * v_high.transpose();
  if (low > 0.) projected += low * v_low * v_low.transpose();
  if (plus > 0.) projected += plus * q.col(1) * q.col(1).transpose();
  if (minus > 0.) projected += minus * q.col(3) * q.col(3).transpose();
  return projected;
}

/// project_isotropic_hessian() for Ψ = e^p, e the symmetric Dirichlet energy |J|² (1 + det⁻²)
/// (`dp` = p e^(p-1)): Ψ_|J|² = dp (1 + det⁻²), Ψ_det = -2 dp |J|² det⁻³
inline Eigen::Matrix4d project_symmetric_dirichlet_hessian(const Eigen::Matrix4d& h, const Eigen::Vector4d& j, double dp)
{
  const double det = j[0] * j[3] - j[1] * j[2];
  const double twice_by_norm = 2 * (1 + 1 / (det * det)), by_det = 2 * j.squaredNorm() / (det * det * det);
  return project_isotropic_hessian(h, j, dp * (twice_by_norm - by_det), dp * (twice_by_norm + by_det));
}

/// the face's term of eq. 18 with the conformal term, weight_f (w_s e^p + w_o |J - T|^2 + w_c c),
/// and when asked its gradient and its Hessian with respect to the six corner values; with
/// `project` the symmetric Dirichlet and conformal parts of the Hessian are projected to positive
/// semidefinite (their negative eigenvalues clamped to 0), so that the Newton system is positive
/// definite (the orientation part already is); `distortion`, when given, gets e (0 for a face left
/// out, infinity for an inverted one)
inline double face_energy(const Uv_energy_face& face, const double x[6], const Uv_energy_weights& w,
                          Eigen::Matrix<double, 6, 1>* gradient = nullptr, Eigen::Matrix<double, 6, 6>* hessian = nullptr,
                          bool project = true, double* distortion = nullptr)
{
  if (distortion) *distortion = 0.;
  if (!(face.weight > 0.)) {
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    return 0.;
  }
  const Eigen::Vector4d j = face_jacobian(face, x);
  const Eigen::Vector4d target(face.target[0], face.target[1], face.target[2], face.target[3]);
  Eigen::Vector4d ge;
  Eigen::Matrix4d he;
  const bool derivatives = gradient || hessian;
  const double e = symmetric_dirichlet(j, derivatives ? &ge : nullptr, hessian ? &he : nullptr);
  if (!std::isfinite(e)) {
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    return std::numeric_limits<double>::infinity();
  }
  if (distortion) *distortion = e;
  const int p = w.norm;
  // e^(p-2), e^(p-1), e^p by multiplication: std::pow was a few percent of an optimization
  double ep2 = 1.;
  for (int k = 2; k < p; ++k) ep2 *= e;
  const double ep1 = p >= 2 ? ep2 * e : std::pow(e, p - 1);
  const double ep = ep1 * e;
  Eigen::Vector4d gc = Eigen::Vector4d::Zero();
  Eigen::Matrix4d hc = Eigen::Matrix4d::Zero();
  const double c = w.conformal > 0. ? conformal_distortion(j, derivatives ? &gc : nullptr, hessian ? &hc : nullptr) : 0.;
  const double value = face.weight * (w.symmetric_dirichlet * ep + w.orientation * (j - target).squaredNorm() + w.conformal * c);
  if (!derivatives) return value;
  const Eigen::Matrix<double, 4, 6> b = face_jacobian_map(face);
  const double dp = p * ep1;
  const Eigen::Vector4d gj = face.weight * (w.symmetric_dirichlet * dp * ge + 2 * w.orientation * (j - target) + w.conformal * gc);
  if (gradient) *gradient = b.transpose() * gj;
  if (hessian) {
    Eigen::Matrix4d hs = dp * he;
    if (p > 1) hs += p * (p - 1) * ep2 * ge * ge.transpose();
    // A positive definite block is kept as it is: rebuilt from its eigenvalues, a nearly degenerate
    // face's small ones drown in the rounding of its large ones (about 1e-16 times the largest)
    if (project && Eigen::LLT<Eigen::Matrix4d>(hs).info() != Eigen::Success) hs = project_symmetric_dirichlet_hessian(hs, j, dp);
    Eigen::Matrix4d hj = face.weight * (w.symmetric_dirichlet * hs + 2 * w.orientation * Eigen::Matrix4d::Identity());
    if (w.conformal > 0.) {
      // Ψ = c = |J|² / det: Ψ_|J|² = 1 / det, Ψ_det = -|J|² / det², and 2 Ψ_|J|² - |Ψ_det| <= 0 always
      const double det = j[0] * j[3] - j[1] * j[2];
      const double by_det = j.squaredNorm() / (det * det);
      if (project) hc = project_isotropic_hessian(hc, j, 2 / det - by_det, 2 / det + by_det);
      hj += face.weight * w.conformal * hc;
    }
    *hessian = b.transpose() * hj * b;
  }
  return value;
}

/// the largest step t in (0, infinity] for which the uv triangle with corners x + s dx stays
/// positively oriented for every s in [0, t) (Smith and Schaefer 2015, section 4): the smallest
/// positive root of its signed area, a quadratic in s; infinity when there is none
inline double largest_positive_step(const double x[6], const double dx[6])
{
  const double a1 = x[1] - x[0], b1 = x[4] - x[3], a2 = x[2] - x[0], b2 = x[5] - x[3];
  const double da1 = dx[1] - dx[0], db1 = dx[4] - dx[3], da2 = dx[2] - dx[0], db2 = dx[5] - dx[3];
  const double c0 = a1 * b2 - a2 * b1;
  const double c1 = a1 * db2 + da1 * b2 - a2 * db1 - da2 * b1;
  const double c2 = da1 * db2 - da2 * db1;
  const double infinity = std::numeric_limits<double>::infinity();
  if (!(c0 > 0.)) return 0.;
  const double scale = std::abs(c0) + std::abs(c1) + std::abs(c2);
  if (std::abs(c2) <= 1e-14 * scale) return c1 < 0. ? -c0 / c1 : infinity;
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc < 0.) return infinity; // no real root: the area keeps the sign of c0 > 0
  const double root = std::sqrt(disc);
  // the two roots, computed without cancellation
  const double q = -0.5 * (c1 + (c1 >= 0. ? root : -root));
  double smallest = infinity;
  for (double t : {q / c2, q != 0. ? c0 / q : infinity})
    if (t > 0. && t < smallest) smallest = t;
  return smallest;
}

} // namespace internal
} // namespace Penner_parameterization
} // namespace CGAL

#endif // CGAL_PENNER_PARAMETERIZATION_LAYOUT_INTERNAL_SYMMETRIC_DIRICHLET_H
