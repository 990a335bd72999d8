// The fan cases end to end through `foisph run` (ctest label long, on
// demand: `ctest -L long`, each test under 10 minutes on 2 cores): C5
// (cases/scenes/fan_bird.toml, docs/cases.md C5) and C6
// (cases/scenes/fan_hail.toml, docs/cases.md C6) on their one fan: C6 at
// the scene's coarse pitch, C5 at its 10 mm and at 7 and 5 mm for the
// zero-pitch limit its band is about. Both scenes carry the same [[shell]] table, so
// they share one relaxed preload, kept in the build folder.
//
// Checked on every run: no particle behind an intact blade
// (max_far_side_particles = 0), the energy balance within 3% of the initial
// energy at every step (energy_error_max), and hourglass energy below 10%
// of the blades' internal energy. The bands on the impulse and the core
// fraction come from the estimates below, each with its reason.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/verify/gci.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
namespace verify = foisph::verify;

const std::string kSource = FOISPH_SOURCE_DIR;
const fs::path kRuns = fs::path(FOISPH_BINARY_DIR) / "fan_long";
const std::string kPreload = "shell.fan.preload_file=\"" + (kRuns / "fan_preload.h5").string() + "\"";

// The fan (docs/cases.md C5) and its blade rule (docs/fan/blade_rule.py).
constexpr double kOmega = 226.8, kRoot = 0.42, kTip = 1.42, kBlades = 18;
constexpr double kAxial = 0.55 * 340.3, kIncidenceDeg = 3.0;

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
double rad(double d) { return d * std::numbers::pi / 180.0; }

/// `foisph run SCENE --out DIR --threads 2 --quiet --set ...`; its exit code.
int foisph_run(const std::string& scene, const fs::path& out, const std::vector<std::string>& sets) {
  std::vector<std::string> args{FOISPH_EXE,
                                "run",
                                kSource + "/cases/scenes/" + scene,
                                "--out",
                                out.string(),
                                "--threads",
                                "2",
                                "--quiet",
                                "--force-new",
                                "--set",
                                kPreload,
                                "--set",
                                "output.plots=false"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(FOISPH_EXE, argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

json summary_of(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return json::parse(in);
}

/// The checks every fan run must pass (see the file's header).
void expect_sound_run(const json& s) {
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["max_far_side_particles"].get<int>(), 0) << "particles behind an intact blade";
  EXPECT_LT(s["energy_error_max"].get<double>(), 0.03);
  double hourglass = 0.0, internal = 0.0;
  for (const auto& part : s["shells"]) {
    hourglass += part["energy_J"]["hourglass"].get<double>();
    internal += part["energy_J"]["internal"].get<double>();
  }
  EXPECT_LT(std::abs(hourglass), 0.1 * internal) << "hourglass " << hourglass << " J, internal " << internal << " J";
}

// C5 at 0.3 m above the root (r = 0.72 m), the bird at 92 m/s, at the
// scene's 10 mm and at 7 and 5 mm: one run per test (FanLong.C5At*), each
// checked for a sound run; FanLong.C5BirdImpulseSum... needs all three
// (ctest fixture c5_sweep) and compares their zero-pitch limit with the
// estimate below.
//
// Estimate of the blades' normal impulse, in the blade frame: the bird's
// relative velocity v_r (Eq. 9) makes beta_b = atan(Omega r / V_p) = 60.6 deg
// with the axis, the chord |phi| = 38.1 deg (the inflow rule), so the bird
// meets a pressure face at the incidence i_b = beta_b - |phi| = 22.5 deg.
// Material that meets a face and then flows along it loses its face-normal
// relative velocity v_r sin(i_b): normal impulse m v_r sin(i_b) (a jet on an
// inclined plate). Only the part of the passage that the relative path
// crosses within the blade row's axial depth c cos(phi) meets a face: of
// the passage width s cos(phi) (s = 2 pi r / 18), a path at i_b to the
// chord crosses it over an axial length s cos(phi) cos(beta_b) / sin(i_b);
// the fraction f = min(1, depth / that) = 0.71. Estimate: f sin(i_b) = 0.27
// of m v_r. It leaves out the leading edges' cutting load, the spread of a
// slice along the face and the blades' centrifugal carrying, so the band is
// a factor 2 either way: well clear of a blade that stops the bird (1, the
// analytic m v_r of Eq. 63) or one that misses it (0).
//
// The estimate is of the continuum problem, so the band applies to the sum
// at zero pitch: the Richardson extrapolation of the three runs (Eq. 59-61,
// the fine-grid phi_ext21), which must converge monotonically for it to
// mean anything. A single run carries a discretisation error that is not
// small at these pitches: the contact surface (half the 18 mm thickness
// plus half a pitch each side of the mid-surface) makes the leading edge a
// blunt edge t + pitch thick, and its load falls with the pitch (docs/fan:
// 0.89 of m v_r at 10 mm, 0.42 of it on the edges; 0.73 at 7 mm, 0.64 at
// 5 mm). The band was stated before the runs and is not widened.
const std::vector<double> kC5Pitches{0.010, 0.007, 0.005};  // coarse to fine [m]

fs::path c5_run_dir(double pitch) {
  return kRuns / ("c5_h030_p" + std::to_string(static_cast<int>(std::lround(pitch * 1000.0))) + "mm");
}

struct BladeImpulses {
  double sum = 0.0, face = 0.0, edge = 0.0;  ///< over m v_r
  double estimate = 0.0;                     ///< f sin(i_b), see above
};

BladeImpulses c5_impulses(const json& s) {
  const double r = kRoot + 0.3, v_p = 92.0, mass = 2.5;
  const double v_r = std::hypot(v_p, kOmega * r);
  const double phi = rad(deg(std::atan(kOmega * r / kAxial)) - kIncidenceDeg);
  const double beta_b = std::atan(kOmega * r / v_p), incidence = beta_b - phi;
  const double chord = 0.2 + 0.1 * (r - kRoot) / (kTip - kRoot);
  const double pitch = 2.0 * std::numbers::pi * r / kBlades;
  const double crossing = pitch * std::cos(phi) * std::cos(beta_b) / std::sin(incidence);
  BladeImpulses out;
  out.estimate = std::min(1.0, chord * std::cos(phi) / crossing) * std::sin(incidence);
  for (const auto& part : s["shells"]) {
    out.sum += part["impulse_Ns"].get<double>();
    // The split of docs/fan/face_and_edge.py: pressure face (normal
    // (cos phi, sin phi)) and leading edge met edge-on (along the chord).
    const double i_t = part["spinning_frame_impulse_Ns"]["tangential"].get<double>();
    const double i_a = part["spinning_frame_impulse_Ns"]["axial"].get<double>();
    out.face -= i_t * std::cos(phi) + i_a * std::sin(phi);
    out.edge += -i_t * std::sin(phi) + i_a * std::cos(phi);
  }
  for (double* x : {&out.sum, &out.face, &out.edge}) *x /= mass * v_r;
  return out;
}

void run_c5(double pitch) {
  const fs::path out = c5_run_dir(pitch);
  std::vector<std::string> sets;
  if (pitch != kC5Pitches.front()) sets.push_back("body.bird.pitch=" + std::to_string(pitch));
  ASSERT_EQ(foisph_run("fan_bird.toml", out, sets), 0);
  const json s = summary_of(out);
  expect_sound_run(s);
  const BladeImpulses b = c5_impulses(s);
  std::cout << "C5 0.3 m, " << pitch * 1000.0 << " mm: sum of blade impulses / m v_r = " << b.sum << "; pressure faces "
            << b.face << ", leading edges " << b.edge << "\n";
}

TEST(FanLong, C5At10mmPitch) { run_c5(0.010); }
TEST(FanLong, C5At7mmPitch) { run_c5(0.007); }
TEST(FanLong, C5At5mmPitch) { run_c5(0.005); }

TEST(FanLong, C5BirdImpulseSumFollowsTheDeflectingBladeEstimate) {
  std::vector<BladeImpulses> runs;  // coarse to fine
  for (double pitch : kC5Pitches) {
    const fs::path dir = c5_run_dir(pitch);
    ASSERT_TRUE(fs::exists(dir / "summary.json")) << dir << ": run FanLong.C5At* first (ctest fixture c5_sweep)";
    runs.push_back(c5_impulses(summary_of(dir)));
  }
  verify::GciInput in;
  in.phi3 = runs[0].sum, in.phi2 = runs[1].sum, in.phi1 = runs[2].sum;
  in.r32 = kC5Pitches[0] / kC5Pitches[1], in.r21 = kC5Pitches[1] / kC5Pitches[2];
  const verify::GciResult g = verify::grid_convergence_index(in);
  std::cout << "C5 0.3 m: sums " << in.phi3 << " / " << in.phi2 << " / " << in.phi1 << " at 10 / 7 / 5 mm; p " << g.p
            << ", GCI21 " << g.gci21 << ", zero-pitch sum " << g.phi_ext21 << " (estimate " << runs[0].estimate
            << ")\n";
  EXPECT_EQ(g.s, 1) << "oscillatory in the pitch: no zero-pitch limit to compare";
  EXPECT_GT(g.phi_ext21, 0.5 * runs[0].estimate);
  EXPECT_LT(g.phi_ext21, 2.0 * runs[0].estimate);
}

// C6 at 0.2 and 0.6 m above the root, the probe "inlet" (the rule
// splitter radius 0.663 m, plane 0.25 m behind the hub centre), one run per
// test (each about a minute on 2 cores).
//
// Estimate: at 0.2 m (r = 0.62 m) the sphere (radius 34 mm) lies wholly
// inside the splitter radius. A fragment the blades carry to their full
// speed Omega r = 141 m/s and release keeps flying straight: over the ~1.4
// ms it needs from the blades to the plane at 250 m/s its radius grows to
// sqrt(r^2 + (Omega r t)^2) = 0.651 m, still inside. So most of the mass
// is ingested by the core: more than half of what crosses the plane. At
// 0.6 m (r = 1.02 m) the sphere lies wholly outside it, and the turning
// blades throw ice outwards, never inwards: at most 5% of what crosses
// enters the core (the source: "negligible above" 0.4 m).
double c6_core_fraction(const fs::path& out, const std::vector<std::string>& sets) {
  EXPECT_EQ(foisph_run("fan_hail.toml", out, sets), 0);
  const json s = summary_of(out);
  expect_sound_run(s);
  const json& p = s["ingestion_probes"]["inlet"];
  const double core = p["core_kg"].get<double>(), bypass = p["bypass_kg"].get<double>();
  std::cout << out.filename().string() << ": " << core + bypass << " kg crossed the plane\n";
  return core / std::max(core + bypass, 1e-30);
}

// At 0.2 m at least a tenth of the two spheres' 0.294 kg must reach the
// plane by 4 ms (so the fraction is of the bulk of the ice, not of a few
// early fragments).
TEST(FanLong, C6CoreFractionInsideTheSplitterAt02m) {
  const double fraction = c6_core_fraction(kRuns / "c6_h020", {});
  const json p = summary_of(kRuns / "c6_h020")["ingestion_probes"]["inlet"];
  EXPECT_GT(p["core_kg"].get<double>() + p["bypass_kg"].get<double>(), 0.1 * 0.294);
  std::cout << "C6 core fraction at 0.2 m: " << fraction << "\n";
  EXPECT_GT(fraction, 0.5);
}

TEST(FanLong, C6CoreFractionOutsideTheSplitterAt06m) {
  const double fraction = c6_core_fraction(kRuns / "c6_h060", {"body.hail_a.position=[1.0045, 0.17712, -0.09738]",
                                                               "body.hail_b.position=[-0.98524, -0.264, -0.09738]"});
  std::cout << "C6 core fraction at 0.6 m: " << fraction << "\n";
  EXPECT_LT(fraction, 0.05);
}

}  // namespace
