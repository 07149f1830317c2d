#include "panel/wave_centroid_batch.hpp"

#include <algorithm>
#include <cmath>

namespace hydrobem::panel {
namespace {

// A complex number as two doubles, with just the operations the rule needs, each the
// componentwise arithmetic std::complex does for it (a real operand has no imaginary part): the
// loop over lanes then vectorises as plain double arithmetic.
struct Cx {
  double re, im;
};
inline Cx operator+(Cx a, Cx b) { return {a.re + b.re, a.im + b.im}; }
inline Cx operator-(Cx a, Cx b) { return {a.re - b.re, a.im - b.im}; }
inline Cx operator-(Cx a) { return {-a.re, -a.im}; }
inline Cx operator-(Cx a, double s) { return {a.re - s, a.im}; }
inline Cx operator+(Cx a, double s) { return {a.re + s, a.im}; }
inline Cx operator*(double s, Cx a) { return {s * a.re, s * a.im}; }
inline Cx operator*(Cx a, double s) { return {a.re * s, a.im * s}; }
inline Cx select(bool c, Cx a, Cx b) { return {c ? a.re : b.re, c ? a.im : b.im}; }

struct Lane {
  Cx S, D;
};

// The rule of panel/influence_matrices.hpp for one pair: the derivatives of G_wave(R, v) to the
// third from (G, G_R, G_v) by G_v = K G + 2K / r' differentiated and Laplace's equation
// G_RR + G_R / R + G_vv = 0, then int g dS = A g(c) + (1/2) Q : Hessian(g) and likewise for
// n . grad g. Both branches of the near-axis limit (R < 1e-3 r') are computed and one selected,
// so that the lanes have no branch (1/R may be inf there: it is not selected).
inline Lane lane(Cx g, Cx g_R, Cx g_v, double px, double py, double v, double area, double a_xx,
                 double a_xy, double a_yy, double b_x, double b_y, double c_zz, double nx,
                 double ny, double nz, double K) {
  const double R = std::sqrt(px * px + py * py);
  const double r2 = R * R + v * v, r = std::sqrt(r2), inv_r = 1.0 / r;
  const double inv_r3 = inv_r * inv_r * inv_r, inv_r5 = inv_r3 * inv_r * inv_r;
  const Cx g_vv = K * g_v - 2.0 * K * v * inv_r3;
  const Cx g_Rv = K * g_R - 2.0 * K * R * inv_r3;
  // Near the axis the limits R -> 0: G_R / R -> G_RR = -G_vv / 2, G_RRR -> 0.
  const bool on_axis = R < 1e-3 * r;
  const double reciprocal_R = 1.0 / R;  // computed in every lane, selected off the axis
  const double inv_R = on_axis ? 0.0 : reciprocal_R;
  const double ux = on_axis ? 1.0 : px * inv_R, uy = on_axis ? 0.0 : py * inv_R;  // rho_hat
  const Cx g_R_over_R = select(on_axis, -0.5 * g_vv, g_R * inv_R);
  const Cx g_RR = -g_R_over_R - g_vv;
  const Cx g_vvv = K * g_vv - 2.0 * K * inv_r3 + 6.0 * K * v * v * inv_r5;
  const Cx g_Rvv = K * g_Rv + 6.0 * K * R * v * inv_r5;
  const Cx g_RRv = K * g_RR - 2.0 * K * inv_r3 + 6.0 * K * R * R * inv_r5;
  const Cx g_Rv_over_R = K * g_R_over_R - 2.0 * K * inv_r3;
  // (G_RR - G_R / R) / R and G_RRR = -(G_RR - G_R / R) / R - G_Rvv; both O(R) near the axis.
  const Cx shear = select(on_axis, Cx{0.0, 0.0}, (g_RR - g_R_over_R) * inv_R);
  const Cx g_RRR = -shear - g_Rvv;
  // Q in blocks: horizontal A2, mixed b, vertical c; p = rho_hat . A2 rho_hat, q = rho_hat . b.
  const double tr = a_xx + a_yy;
  const double a_ux = a_xx * ux + a_xy * uy, a_uy = a_xy * ux + a_yy * uy;
  const double p = ux * a_ux + uy * a_uy, q = ux * b_x + uy * b_y;
  // u = Q : Hessian(g) = G_RR p + (G_R / R)(tr - p) + 2 G_Rv q + G_vv c.
  const Cx u = g_RR * p + g_R_over_R * (tr - p) + 2.0 * g_Rv * q + g_vv * c_zz;
  // grad u: d/dzeta through R-independent v; horizontally along rho_hat and across it.
  const Cx du_dzeta = g_RRv * p + g_Rv_over_R * (tr - p) + 2.0 * g_Rvv * q + g_vvv * c_zz;
  const Cx du_dR = g_RRR * p + shear * (tr - p) + 2.0 * g_RRv * q + g_Rvv * c_zz;
  // d rho_hat / d xi_h = (I - rho_hat rho_hat^T) / R: d p = 2 (A2 rho_hat - p rho_hat) / R,
  // d q = (b - q rho_hat) / R; G_RR - G_R / R and G_Rv carry the 1/R.
  const double nu = nx * ux + ny * uy;
  const Cx du_dn_h = du_dR * nu + 2.0 * shear * ((nx * a_ux + ny * a_uy) - p * nu) +
                     2.0 * g_Rv_over_R * ((nx * b_x + ny * b_y) - q * nu);
  const Cx dg_dn = g_R * nu + g_v * nz;
  return {area * g + 0.5 * u, area * dg_dn + 0.5 * (du_dn_h + du_dzeta * nz)};
}

}  // namespace

int WaveCentroidBatch::add(const green::WaveTerms& t, const Eigen::Vector3d& x,
                           const Eigen::Vector3d& centroid, double panel_area,
                           const Eigen::Matrix3d& Q, const Eigen::Vector3d& normal) {
  const int i = add(x, centroid, panel_area, Q, normal);
  set_terms(i, t);
  return i;
}

void WaveCentroidBatch::set_terms(int i, const green::WaveTerms& t) {
  G_re[i] = t.G.real(), G_im[i] = t.G.imag();
  G_R_re[i] = t.dG_dR.real(), G_R_im[i] = t.dG_dR.imag();
  G_v_re[i] = t.dG_dv.real(), G_v_im[i] = t.dG_dv.imag();
}

int WaveCentroidBatch::add(const Eigen::Vector3d& x, const Eigen::Vector3d& centroid,
                           double panel_area, const Eigen::Matrix3d& Q,
                           const Eigen::Vector3d& normal) {
  const int i = count++;
  px[i] = centroid.x() - x.x(), py[i] = centroid.y() - x.y();
  v[i] = std::min(x.z() + centroid.z(), 0.0);
  area[i] = panel_area;
  Q_xx[i] = Q(0, 0), Q_xy[i] = Q(0, 1), Q_yy[i] = Q(1, 1);
  Q_xz[i] = Q(0, 2), Q_yz[i] = Q(1, 2), Q_zz[i] = Q(2, 2);
  n_x[i] = normal.x(), n_y[i] = normal.y(), n_z[i] = normal.z();
  return i;
}

__attribute__((target_clones("avx512f", "avx2", "default")))
void evaluate(WaveCentroidBatch& b, double K) {
  const int n = b.count;
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const Lane out = lane({b.G_re[i], b.G_im[i]}, {b.G_R_re[i], b.G_R_im[i]},
                          {b.G_v_re[i], b.G_v_im[i]}, b.px[i], b.py[i], b.v[i], b.area[i],
                          b.Q_xx[i], b.Q_xy[i], b.Q_yy[i], b.Q_xz[i], b.Q_yz[i], b.Q_zz[i],
                          b.n_x[i], b.n_y[i], b.n_z[i], K);
    b.S_re[i] = out.S.re, b.S_im[i] = out.S.im, b.D_re[i] = out.D.re, b.D_im[i] = out.D.im;
  }
}

Eigen::Vector2cd wave_centroid_rule(const green::WaveTerms& t, const Eigen::Vector3d& x,
                                    const Eigen::Vector3d& centroid, double area,
                                    const Eigen::Matrix3d& Q, const Eigen::Vector3d& normal,
                                    double K) {
  const Lane out = lane({t.G.real(), t.G.imag()}, {t.dG_dR.real(), t.dG_dR.imag()},
                        {t.dG_dv.real(), t.dG_dv.imag()}, centroid.x() - x.x(),
                        centroid.y() - x.y(), std::min(x.z() + centroid.z(), 0.0), area, Q(0, 0),
                        Q(0, 1), Q(1, 1), Q(0, 2), Q(1, 2), Q(2, 2), normal.x(), normal.y(),
                        normal.z(), K);
  return Eigen::Vector2cd(std::complex<double>(out.S.re, out.S.im),
                          std::complex<double>(out.D.re, out.D.im));
}

}  // namespace hydrobem::panel
