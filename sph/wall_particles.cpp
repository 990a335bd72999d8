#include "sph/wall_particles.h"

#include <algorithm>
#include <stdexcept>

#include "eos/inverse_density.h"
#include "sph/cell_list.h"
#include "sph/kernel.h"
#include "sph/neighbour_list.h"

namespace foisph::sph {

double WallParticles::h_max() const {
  double m = 0.0;
  for (double v : h) m = std::max(m, v);
  return m;
}

std::size_t WallParticles::add_wall(const Wall& w, const GeneratedWall& particles, double rest_density, double h_wall) {
  if (!(rest_density > 0.0)) throw std::invalid_argument("wall '" + w.name + "': rest density must be > 0");
  if (!(h_wall > 0.0)) throw std::invalid_argument("wall '" + w.name + "': smoothing length must be > 0");
  if (walls.size() >= 0xffff) throw std::invalid_argument("too many walls");
  const auto index = static_cast<std::uint16_t>(walls.size());
  walls.push_back(w);
  const double mass = rest_density * particles.particle_volume;
  for (const Vec3& p : particles.x) {
    x.push_back(p);
    m.push_back(mass);
    h.push_back(h_wall);
    wall.push_back(index);
    v_wall.push_back(w.velocity);
    a_wall.push_back(w.acceleration);
    no_slip.push_back(w.slip == WallSlip::NoSlip);
  }
  const std::size_t n = x.size();
  p.resize(n, 0.0);
  rho.resize(n, rest_density);
  c.resize(n, 0.0);
  e.resize(n, 0.0);
  v_viscous = v_wall;
  material.resize(n, 0);
  force.assign(n, Vec3::Zero());
  wall_force.assign(walls.size(), Vec3::Zero());
  return index;
}

void WallParticles::take_rest_density_from_fluid(std::size_t index, const ParticleSet& fluid, double radius,
                                                 const PeriodicBox& box) {
  if (fluid.size() == 0 || !(radius > 0.0)) return;
  CellList cells;
  cells.build(fluid.x, radius, box);
  for (std::size_t w = 0; w < size(); ++w) {
    if (wall[w] != index) continue;
    double nearest = radius * radius, density = 0.0;
    cells.for_each_candidate(x[w], [&](std::uint32_t f) {
      const double d2 = box.minimum_image(x[w] - fluid.x[f]).squaredNorm();
      if (d2 < nearest) nearest = d2, density = fluid.rho[f];
    });
    if (density <= 0.0) continue;
    m[w] *= density / rho[w];
    rho[w] = density;
  }
}

void update_wall_state(WallParticles& B, const ParticleSet& P, const NeighbourList& neighbours,
                       const std::vector<Material>& materials, const Vec3& body_force) {
  const std::size_t n = B.size();
  if (n == 0) return;
  if (materials.empty()) throw std::invalid_argument("update_wall_state: no material");
  const PeriodicBox& box = neighbours.periodic_box();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < n; ++w) {
    double sum_w = 0.0, sum_p = 0.0, sum_rho = 0.0, sum_e = 0.0, sum_c = 0.0, w_best = 0.0;
    Vec3 sum_rho_r = Vec3::Zero(), sum_v = Vec3::Zero();
    std::uint16_t mat = 0;
    for (const std::uint32_t f : neighbours.fluid_near_wall(w)) {
      const Vec3 r = box.minimum_image(B.x[w] - P.x[f]);
      const double W = Kernel3D::value(r.norm(), 0.5 * (B.h[w] + P.h[f]));
      if (W <= 0.0) continue;
      sum_w += W;
      sum_p += P.p[f] * W;
      sum_rho_r += (P.rho[f] * W) * r;
      sum_rho += W * P.rho[f];
      sum_v += W * P.v[f];
      sum_e += W * P.e[f];
      sum_c += W * P.c[f];
      if (W > w_best) w_best = W, mat = P.material[f];
    }
    B.material[w] = mat;
    if (sum_w <= 0.0) {
      B.p[w] = 0.0;
      B.rho[w] = materials[0].rho0;
      B.c[w] = B.e[w] = 0.0;
      B.v_viscous[w] = B.v_wall[w];
      continue;
    }
    const Material& m = materials[mat];
    const double p = std::max((sum_p + (body_force - B.a_wall[w]).dot(sum_rho_r)) / sum_w, -m.pressure_cutoff);
    B.p[w] = p;
    B.e[w] = sum_e / sum_w;
    B.c[w] = sum_c / sum_w;
    B.v_viscous[w] = 2.0 * B.v_wall[w] - sum_v / sum_w;
    B.rho[w] = eos::inverse_density(m.eos, p, B.e[w], sum_rho / sum_w);  // guess: the fluid's density
  }
}

}  // namespace foisph::sph
