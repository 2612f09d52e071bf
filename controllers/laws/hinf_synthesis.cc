#include "controllers/laws/hinf_synthesis.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

// SLICOT 5.0 SB10DD (Fortran 77, gfortran ABI: 32-bit INTEGER and LOGICAL,
// column-major arrays, no CHARACTER argument). B = [B1 B2], C = [C1; C2],
// D = [D11 D12; D21 D22] with NCON = columns of B2, NMEAS = rows of C2.
extern "C" void sb10dd_(const int* n, const int* m, const int* np, const int* ncon, const int* nmeas,
                        const double* gamma, const double* a, const int* lda, const double* b, const int* ldb,
                        const double* c, const int* ldc, const double* d, const int* ldd, double* ak, const int* ldak,
                        double* bk, const int* ldbk, double* ck, const int* ldck, double* dk, const int* lddk,
                        double* x, const int* ldx, double* z, const int* ldz, double* rcond, const double* tol,
                        int* iwork, double* dwork, const int* ldwork, int* bwork, int* info);

namespace elevsim {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("hinf synthesis: " + what);
}

void check_sizes(const GeneralizedPlant& P) {
  const auto n = P.A.rows(), m1 = P.B1.cols(), m2 = P.B2.cols(), p1 = P.C1.rows(), p2 = P.C2.rows();
  require(P.A.cols() == n && P.B1.rows() == n && P.B2.rows() == n && P.C1.cols() == n && P.C2.cols() == n,
          "A, B1, B2, C1, C2 do not share the state's size");
  require(P.D11.rows() == p1 && P.D11.cols() == m1 && P.D12.rows() == p1 && P.D12.cols() == m2 && P.D21.rows() == p2 &&
              P.D21.cols() == m1,
          "D11, D12, D21 do not match the inputs and outputs");
  require(m2 <= p1 && p2 <= m1, "more commands than performance outputs, or more measurements than disturbances");
  for (const Eigen::MatrixXd* M : {&P.A, &P.B1, &P.B2, &P.C1, &P.C2, &P.D11, &P.D12, &P.D21})
    require(M->allFinite(), "the plant has non-finite entries");
  // (A2), checked here with a message of its own (SB10DD tests it after the rank conditions (A3), (A4))
  const auto rank = [](const Eigen::MatrixXd& M) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
    svd.setThreshold(1e3 * Eigen::NumTraits<double>::epsilon());
    return svd.rank();
  };
  require(rank(P.D12) == m2, "D12 is not of full column rank (every command needs a weight)");
  require(rank(P.D21) == p2, "D21 is not of full row rank (every measurement needs its noise)");
}

std::string sb10dd_reason(int info) {
  switch (info) {
    case 1: return "the control problem has an invariant zero on the unit circle ([A - zI, B2; C1, D12] loses rank)";
    case 2: return "the filtering problem has an invariant zero on the unit circle ([A - zI, B1; C2, D21] loses rank)";
    case 3: return "D12 is not of full column rank (every command needs a weight)";
    case 4: return "D21 is not of full row rank (every measurement needs its noise)";
    case 8: return "Im2 + DKHAT D22 is singular";
    case 9: return "an SVD did not converge";
    default: return "SB10DD returned INFO = " + std::to_string(info);
  }
}

double spectral_radius(const Eigen::MatrixXd& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

// the admissibility check's grid, in cycles per sample: 1e-6 is 0.001 Hz at 1 kHz
constexpr double kCheckGridLowest = 1e-6;
constexpr int kCheckGridPoints = 400;

}  // namespace

std::optional<OutputFeedback> hinf_controller_at(const GeneralizedPlant& P, double gamma) {
  check_sizes(P);
  require(std::isfinite(gamma) && gamma > 0, "gamma must be positive");
  const int n = static_cast<int>(P.A.rows()), m1 = static_cast<int>(P.B1.cols()), m2 = static_cast<int>(P.B2.cols());
  const int p1 = static_cast<int>(P.C1.rows()), p2 = static_cast<int>(P.C2.rows());
  const int m = m1 + m2, np = p1 + p2;
  Eigen::MatrixXd B(n, m), C(np, n), D = Eigen::MatrixXd::Zero(np, m);
  B << P.B1, P.B2;
  C << P.C1, P.C2;
  D.topLeftCorner(p1, m1) = P.D11;
  D.topRightCorner(p1, m2) = P.D12;
  D.bottomLeftCorner(p2, m1) = P.D21;
  OutputFeedback K;
  K.AK.setZero(n, n);
  K.BK.setZero(n, p2);
  K.CK.setZero(m2, n);
  K.DK.setZero(m2, p2);
  Eigen::MatrixXd X(n, n), Z(n, n);
  double rcond[8];
  const double tol = 0;  // SB10DD's default, 1000 eps
  // workspace: the routine's upper bound, with q = max(m1, m2, p1, p2)
  const int q = std::max({m1, m2, p1, p2});
  const int lw1 = (n + q) * (n + q + 6);
  const int lw2 = 13 * n * n + m * m + 2 * q * q + n * (m + q) +
                  std::max(m * (m + 7 * n), 2 * q * (8 * n + m + 2 * q)) + 6 * n +
                  std::max({14 * n + 23, 16 * n, 2 * n + std::max(m, 2 * q), 3 * std::max(m, 2 * q)});
  const int ldwork = std::max(lw1, lw2);
  std::vector<double> dwork(static_cast<std::size_t>(ldwork));
  std::vector<int> iwork(static_cast<std::size_t>(std::max({2 * std::max(m2, n), m, m2 + p2, n * n, 1})));
  std::vector<int> bwork(static_cast<std::size_t>(std::max(2 * n, 1)));
  const int lda = std::max(1, n), ldb = lda, ldc = std::max(1, np), ldd = ldc, ldak = lda, ldbk = lda;
  const int ldck = std::max(1, m2), lddk = ldck;
  int info = 0;
  sb10dd_(&n, &m, &np, &m2, &p2, &gamma, P.A.data(), &lda, B.data(), &ldb, C.data(), &ldc, D.data(), &ldd, K.AK.data(),
          &ldak, K.BK.data(), &ldbk, K.CK.data(), &ldck, K.DK.data(), &lddk, X.data(), &lda, Z.data(), &lda, rcond,
          &tol, iwork.data(), dwork.data(), &ldwork, bwork.data(), &info);
  if (info == 5 || info == 6 || info == 7) return std::nullopt;  // gamma below what any controller reaches
  if (info != 0) throw std::invalid_argument("hinf synthesis: " + sb10dd_reason(info));
  if (!(K.AK.allFinite() && K.BK.allFinite() && K.CK.allFinite() && K.DK.allFinite())) return std::nullopt;
  // SB10DD's own admissibility test is not to be trusted near the optimum on a
  // fast-sampled plant (its Z equation's condition reaches 1e-7 on the car):
  // there it returns controllers whose closed loop exceeds gamma. So the loop
  // is checked: stable, and its norm on a frequency grid within gamma.
  const ClosedLoop T = close_loop(P, K);
  if (spectral_radius(T.A) >= 1) return std::nullopt;
  if (hinf_norm_on_grid(T, 1.0, kCheckGridLowest, kCheckGridPoints) > gamma * (1 + 1e-9)) return std::nullopt;
  return K;
}

HinfSynthesis synthesise_hinf(const GeneralizedPlant& P, double factor, double rel_tol) {
  require(factor >= 1 && std::isfinite(factor), "the factor over the optimum must be at least 1");
  require(rel_tol > 0 && rel_tol < 1, "the bisection's relative width must be in (0, 1)");
  double hi = 1;
  std::optional<OutputFeedback> k = hinf_controller_at(P, hi);
  while (!k) {
    hi *= 4;
    if (hi > 1e8) throw std::runtime_error("hinf synthesis: no gamma up to 1e8 is admissible");
    k = hinf_controller_at(P, hi);
  }
  double lo = hi / 4;
  while (hinf_controller_at(P, lo)) {  // an admissible gamma below: go down until one is refused
    hi = lo;
    lo /= 4;
    if (lo < 1e-12) throw std::runtime_error("hinf synthesis: every gamma down to 1e-12 is admissible");
  }
  while (hi / lo > 1 + rel_tol) {
    const double mid = std::sqrt(hi * lo);
    (hinf_controller_at(P, mid) ? hi : lo) = mid;
  }
  HinfSynthesis s;
  s.gamma_reached = hi;
  s.gamma_refused = lo;
  s.gamma = factor * hi;
  std::optional<OutputFeedback> at = hinf_controller_at(P, s.gamma);
  if (!at) throw std::runtime_error("hinf synthesis: gamma " + std::to_string(s.gamma) + " above the optimum refused");
  s.controller = std::move(*at);
  return s;
}

ClosedLoop close_loop(const GeneralizedPlant& P, const OutputFeedback& K) {
  // u = CK x + DK y, y = C2 s + D21 w
  const auto n = P.A.rows(), nk = K.AK.rows();
  ClosedLoop T;
  T.A.resize(n + nk, n + nk);
  T.A << P.A + P.B2 * K.DK * P.C2, P.B2 * K.CK, K.BK * P.C2, K.AK;
  T.B.resize(n + nk, P.B1.cols());
  T.B << P.B1 + P.B2 * K.DK * P.D21, K.BK * P.D21;
  T.C.resize(P.C1.rows(), n + nk);
  T.C << P.C1 + P.D12 * K.DK * P.C2, P.D12 * K.CK;
  T.D = P.D11 + P.D12 * K.DK * P.D21;
  return T;
}

double hinf_norm_on_grid(const ClosedLoop& T, double dt, double f_lo, int points) {
  const auto n = T.A.rows();
  const double f_hi = 0.5 / dt;
  auto gain = [&](double f) {
    const std::complex<double> zk = std::polar(1.0, 2 * M_PI * f * dt);
    Eigen::MatrixXcd M = zk * Eigen::MatrixXcd::Identity(n, n) - T.A.cast<std::complex<double>>();
    const Eigen::MatrixXcd G =
        T.C.cast<std::complex<double>>() * M.partialPivLu().solve(T.B.cast<std::complex<double>>()) +
        T.D.cast<std::complex<double>>();
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0);
  };
  std::vector<double> f(static_cast<std::size_t>(points)), g(f.size());
  for (int i = 0; i < points; ++i) {
    f[i] = f_lo * std::pow(f_hi / f_lo, static_cast<double>(i) / (points - 1));
    g[i] = gain(f[i]);
  }
  double best = std::max(gain(0.0), *std::max_element(g.begin(), g.end()));
  for (int i = 1; i + 1 < points; ++i) {
    if (g[i] < g[i - 1] || g[i] < g[i + 1]) continue;
    double a = f[i - 1], b = f[i + 1];  // golden section on the bracket of a local maximum
    const double r = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - r * (b - a), d = a + r * (b - a), gc = gain(c), gd = gain(d);
    for (int it = 0; it < 40; ++it) {
      if (gc > gd) {
        b = d, d = c, gd = gc, c = b - r * (b - a), gc = gain(c);
      } else {
        a = c, c = d, gc = gd, d = a + r * (b - a), gd = gain(d);
      }
    }
    best = std::max({best, gc, gd});
  }
  return best;
}

}  // namespace elevsim
