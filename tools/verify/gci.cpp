#include "tools/verify/gci.h"

#include <cmath>
#include <sstream>
#include <string>

namespace foisph::verify {
namespace {

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("GCI: " + why); }

}  // namespace

GciResult grid_convergence_index(const GciInput& in, const GciOptions& opt) {
  for (double v : {in.phi1, in.phi2, in.phi3, in.r21, in.r32})
    if (!std::isfinite(v)) fail("non-finite input");
  if (!(in.r21 > 1.0)) fail("r21 = " + fmt(in.r21) + " must be > 1 (grid 1 is the finest)");
  if (!(in.r32 > 1.0)) fail("r32 = " + fmt(in.r32) + " must be > 1 (grid 3 is the coarsest)");
  if (in.phi1 == 0.0 || in.phi2 == 0.0) fail("phi1 and phi2 must be non-zero (relative errors divide by them)");
  const double eps21 = in.phi2 - in.phi1;
  const double eps32 = in.phi3 - in.phi2;
  if (eps21 == 0.0) fail("eps21 = phi2 - phi1 = 0: fine and medium values are equal, the order is undefined");
  if (eps32 == 0.0) fail("eps32 = phi3 - phi2 = 0: medium and coarse values are equal, the order is undefined");
  if (!(opt.safety_factor > 0.0)) fail("safety factor must be positive");

  GciResult r;
  r.s = (eps32 / eps21) > 0.0 ? 1 : -1;
  const double s = r.s;
  const double log_ratio = std::log(std::abs(eps32 / eps21));
  const double ln_r21 = std::log(in.r21);
  const bool equal_ratios = in.r21 == in.r32;

  auto q_of = [&](double p) {
    return equal_ratios ? 0.0 : std::log((std::pow(in.r21, p) - s) / (std::pow(in.r32, p) - s));
  };
  double p = std::abs(log_ratio) / ln_r21;  // q = 0 start
  int it = 0;
  for (;;) {
    if (equal_ratios) break;
    if (++it > opt.max_iterations)
      fail("fixed-point iteration for p did not converge in " + std::to_string(opt.max_iterations) +
           " iterations (last p = " + fmt(p) + ")");
    const double q = q_of(p);
    const double p_new = std::abs(log_ratio + q) / ln_r21;
    if (!std::isfinite(p_new)) fail("fixed-point iteration for p diverged (q(p) not finite at p = " + fmt(p) + ")");
    const bool done = std::abs(p_new - p) <= opt.tolerance * std::max(1.0, std::abs(p_new));
    p = p_new;
    if (done) break;
  }
  if (!(p > 0.0)) fail("apparent order p = " + fmt(p) + ": no convergence with refinement");
  r.p = p;
  r.q = q_of(p);
  r.iterations = it;

  const double r21p = std::pow(in.r21, p), r32p = std::pow(in.r32, p);
  r.phi_ext21 = (r21p * in.phi1 - in.phi2) / (r21p - 1.0);
  r.phi_ext32 = (r32p * in.phi2 - in.phi3) / (r32p - 1.0);
  r.e_a21 = std::abs((in.phi1 - in.phi2) / in.phi1);
  r.e_a32 = std::abs((in.phi2 - in.phi3) / in.phi2);
  r.e_ext21 = std::abs((r.phi_ext21 - in.phi1) / r.phi_ext21);
  r.e_ext32 = std::abs((r.phi_ext32 - in.phi2) / r.phi_ext32);
  r.gci21 = opt.safety_factor * r.e_a21 / (r21p - 1.0);
  r.gci32 = opt.safety_factor * r.e_a32 / (r32p - 1.0);
  r.asymptotic_ratio = r.gci32 / (r21p * r.gci21);
  return r;
}

double refinement_ratio_from_pitches(double h_coarse, double h_fine) {
  if (!(h_coarse > 0.0) || !(h_fine > 0.0) || !std::isfinite(h_coarse) || !std::isfinite(h_fine))
    fail("pitches must be positive and finite (got coarse " + fmt(h_coarse) + ", fine " + fmt(h_fine) + ")");
  const double r = h_coarse / h_fine;
  if (!(r > 1.0)) fail("refinement ratio h_coarse/h_fine = " + fmt(r) + " must be > 1");
  return r;
}

double refinement_ratio_from_counts(double n_fine, double n_coarse, int dim) {
  if (dim != 2 && dim != 3) fail("dimension must be 2 or 3, got " + std::to_string(dim));
  if (!(n_fine > 0.0) || !(n_coarse > 0.0) || !std::isfinite(n_fine) || !std::isfinite(n_coarse))
    fail("particle counts must be positive (got fine " + fmt(n_fine) + ", coarse " + fmt(n_coarse) + ")");
  const double r = std::pow(n_fine / n_coarse, 1.0 / dim);
  if (!(r > 1.0)) fail("refinement ratio (N_fine/N_coarse)^(1/d) = " + fmt(r) + " must be > 1");
  return r;
}

}  // namespace foisph::verify
