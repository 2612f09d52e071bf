#include "controllers/laws/riccati.h"

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

// SLICOT 5.0 SB02OD (Fortran 77, gfortran ABI): INTEGER and LOGICAL are 32-bit,
// arrays column-major, one hidden length (size_t) per CHARACTER argument at
// the end.  Solves (DICO = 'D')
//   X = A'XA - (L + A'XB)(R + B'XB)^{-1}(L + A'XB)' + Q
// from the stable deflating subspace [U1; U2] of the extended pencil
//   | A  0  B |     | I  0   0 |
//   | Q -I  L | - z | 0 -A'  0 |,   X = U2 U1^{-1}.
//   | L' 0  R |     | 0 -B'  0 |
// Q, R and L are scaled in place and restored on exit.
extern "C" void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl,
                        const char* sort, const int* n, const int* m, const int* p, const double* a, const int* lda,
                        const double* b, const int* ldb, double* q, const int* ldq, double* r, const int* ldr,
                        double* l, const int* ldl, double* rcond, double* x, const int* ldx, double* alfar,
                        double* alfai, double* beta, double* s, const int* lds, double* t, const int* ldt, double* u,
                        const int* ldu, const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork,
                        int* info, std::size_t dico_len, std::size_t jobb_len, std::size_t fact_len,
                        std::size_t uplo_len, std::size_t jobl_len, std::size_t sort_len);

namespace elevsim {

namespace {

// how the matrices are called by the public function that reached the solver,
// so that messages name the caller's arguments
struct Names {
  const char* fn;
  const char* A;
  const char* B;
  const char* Q;
  const char* R;
  const char* S;
  const char* not_stabilisable;  // "(A,B) not stabilisable" in the caller's terms
  const char* not_detectable;
};

constexpr Names kDareNames{"solve_dare", "A", "B", "Q", "R", "S", "(A,B) not stabilisable", "(A,Q) not detectable"};
// dual problem: A -> A', B -> C', Q -> W, R -> V
constexpr Names kKalmanNames{"steady_state_kalman",
                             "A'",
                             "C'",
                             "W",
                             "V",
                             "S",
                             "(A,C) not detectable",
                             "(A,W) not stabilisable (noise does not reach a mode)"};

std::string dims(const Eigen::MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

void require_shape(const Names& nm, const char* name, const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols) {
  if (M.rows() != rows || M.cols() != cols)
    throw std::invalid_argument(std::string(nm.fn) + ": " + name + " is " + dims(M) + ", expected " +
                                std::to_string(rows) + "x" + std::to_string(cols));
  if (!M.allFinite()) throw std::invalid_argument(std::string(nm.fn) + ": " + name + " has non-finite entries");
}

// 0.5 (M + M'), after checking that M is symmetric to rounding (SB02OD reads one triangle only)
Eigen::MatrixXd symmetric(const Names& nm, const char* name, const Eigen::MatrixXd& M) {
  const double asym = (M - M.transpose()).norm();
  if (asym > 1e-10 * std::max(M.norm(), 1e-300))
    throw std::invalid_argument(std::string(nm.fn) + ": " + name +
                                " is not symmetric (||M - M'||_F = " + std::to_string(asym) + ")");
  return 0.5 * (M + M.transpose());
}

std::string sb02od_message(int info, const Names& nm) {
  const std::string both = std::string(nm.not_stabilisable) + " or " + nm.not_detectable;
  switch (info) {
    case 1:
      return "the extended (2n+m) pencil is singular after compression: " + std::string(nm.R) + " (with " + nm.B +
             ", " + nm.S + ") numerically singular";
    case 2: return "the QZ algorithm failed to converge";
    case 3:
      return "reordering of the generalised eigenvalues failed (eigenvalues too close to swap, "
             "close to the unit circle): " +
             both + "?";
    case 4:
      return "after reordering, rounding moved eigenvalues across the unit circle: the symplectic "
             "pencil has eigenvalues (numerically) on the unit circle: " +
             both;
    case 5:
      return "the stable deflating subspace does not have dimension n: the symplectic pencil has "
             "eigenvalues on the unit circle: " +
             both;
    case 6:
      return "U1 in X = U2 U1^{-1} is (nearly) singular: no stabilising solution exists, typically " +
             std::string(nm.not_stabilisable);
    default: return "illegal argument " + std::to_string(-info) + " (internal error of the wrapper)";
  }
}

DareSolution solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q_in,
                   const Eigen::MatrixXd& R_in, const Eigen::MatrixXd& S_in, const Names& nm) {
  const std::string fn = nm.fn;
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n < 1) throw std::invalid_argument(fn + ": " + nm.A + " is empty");
  if (m < 1) throw std::invalid_argument(fn + ": " + nm.B + " has no columns");
  require_shape(nm, nm.A, A, n, n);
  require_shape(nm, nm.B, B, n, m);
  require_shape(nm, nm.Q, Q_in, n, n);
  require_shape(nm, nm.R, R_in, m, m);
  const bool has_s = S_in.size() != 0;
  if (has_s) require_shape(nm, nm.S, S_in, n, m);
  Eigen::MatrixXd Q = symmetric(nm, nm.Q, Q_in);
  Eigen::MatrixXd R = symmetric(nm, nm.R, R_in);
  if (Eigen::LLT<Eigen::MatrixXd>(R).info() != Eigen::Success)
    throw std::invalid_argument(fn + ": " + nm.R + " is not positive definite");
  Eigen::MatrixXd S = has_s ? S_in : Eigen::MatrixXd::Zero(n, m);

  // SB02OD workspace (SLICOT 5.0 documentation); DWORK generously above the minimum
  // max(14n+23, 16n, 2n+m, 3m) so that DGGES can block
  const int N = static_cast<int>(n), M = static_cast<int>(m), P = 0;
  const int nn = 2 * N, nnm = 2 * N + M;
  const int ldwork = std::max({14 * N + 23, 16 * N, nnm, 3 * M, 64 * nnm});
  Eigen::MatrixXd a = A, b = B, X(n, n), Ss(nnm, nnm), T(nnm, nn), U(nn, nn);
  std::vector<double> alfar(nn), alfai(nn), beta(nn), dwork(ldwork);
  std::vector<int> iwork(std::max({1, M, nn})), bwork(nn);
  double rcond = 0, tol = 0;  // tol <= 0: SLICOT's default (machine epsilon)
  int info = 0;
  const int one = 1;
  double l_dummy = 0;
  sb02od_("D", "B", "N", "U", has_s ? "N" : "Z", "S", &N, &M, &P, a.data(), &N, b.data(), &N, Q.data(), &N, R.data(),
          &M, has_s ? S.data() : &l_dummy, has_s ? &N : &one, &rcond, X.data(), &N, alfar.data(), alfai.data(),
          beta.data(), Ss.data(), &nnm, T.data(), &nnm, U.data(), &nn, &tol, iwork.data(), dwork.data(), &ldwork,
          bwork.data(), &info, 1, 1, 1, 1, 1, 1);
  if (info != 0)
    throw std::runtime_error(fn + ": SB02OD failed (INFO = " + std::to_string(info) + "): " + sb02od_message(info, nm));

  DareSolution sol;
  sol.X = 0.5 * (X + X.transpose());
  sol.rcond = rcond;
  const Eigen::MatrixXd& Xs = sol.X;
  // K = (R + B'XB)^{-1}(B'XA + S')
  const Eigen::MatrixXd G = R + B.transpose() * Xs * B;
  const Eigen::MatrixXd H = B.transpose() * Xs * A + S.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> Gf(G);
  if (Gf.info() != Eigen::Success || Gf.rcond() < 1e-14)
    throw std::runtime_error(fn + ": R + B'XB is singular for the computed X");
  sol.K = Gf.solve(H);

  // residual of X = A'XA - (A'XB + S) K + Q
  const Eigen::MatrixXd rhs = A.transpose() * Xs * A - H.transpose() * sol.K + Q;
  sol.residual = (Xs - rhs).norm() / std::max(1.0, Xs.norm());

  // stabilising: spectral radius of A - BK below 1
  sol.closed_loop_poles = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * sol.K, false).eigenvalues();
  const double rho = sol.closed_loop_poles.cwiseAbs().maxCoeff();
  if (!(rho < 1.0)) {
    std::ostringstream os;
    os << fn << ": the computed solution is not stabilising, spectral radius of the closed loop = " << rho << ": "
       << nm.not_stabilisable << " or " << nm.not_detectable;
    throw std::runtime_error(os.str());
  }
  if (!(sol.residual <= kDareResidualTolerance)) {
    std::ostringstream os;
    os << fn << ": inaccurate Riccati solution, relative residual " << sol.residual << " > " << kDareResidualTolerance
       << " (SB02OD rcond = " << rcond << ")";
    throw std::runtime_error(os.str());
  }
  return sol;
}

}  // namespace

DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R, const Eigen::MatrixXd& S) {
  return solve(A, B, Q, R, S, kDareNames);
}

KalmanFilterGains steady_state_kalman(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::MatrixXd& W,
                                      const Eigen::MatrixXd& V, const Eigen::MatrixXd& S) {
  constexpr Names nm{"steady_state_kalman", "A", "C", "W", "V", "-", "", ""};
  const Eigen::Index n = A.rows(), p = C.rows();
  if (n < 1) throw std::invalid_argument("steady_state_kalman: A is empty");
  if (p < 1) throw std::invalid_argument("steady_state_kalman: C has no rows");
  require_shape(nm, "A", A, n, n);
  require_shape(nm, "C", C, p, n);
  require_shape(nm, "W", W, n, n);
  require_shape(nm, "V", V, p, p);
  if (S.size() > 0) require_shape(nm, "S", S, n, p);

  // dual DARE: P = A P A' + W - (A P C' + S)(C P C' + V)^{-1}(A P C' + S)'  (A -> A', B -> C', Q -> W, R -> V)
  const DareSolution d = solve(A.transpose(), C.transpose(), W, V, S, kKalmanNames);
  KalmanFilterGains g;
  g.P = d.X;
  // L = P C'(C P C' + V)^{-1}, M = S (C P C' + V)^{-1}, Kp = A L + M  (= d.K')
  const Eigen::MatrixXd Sy = C * g.P * C.transpose() + 0.5 * (V + V.transpose());
  const auto Sy_ldlt = Sy.ldlt();
  g.L = Sy_ldlt.solve(C * g.P).transpose();
  g.Kp = A * g.L;
  if (S.size() > 0) {
    g.M = Sy_ldlt.solve(S.transpose()).transpose();
    g.Kp += g.M;
  } else {
    g.M = Eigen::MatrixXd::Zero(n, p);
  }
  return g;
}

}  // namespace elevsim
