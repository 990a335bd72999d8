#include "contact/shell_coupling.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace foisph::contact {

ShellCoupling::ShellCoupling(std::vector<Pair> contacts, std::vector<Hub> hubs)
    : contacts_(std::move(contacts)),
      hubs_(std::move(hubs)),
      loads_(hubs_.size()),
      records_(hubs_.size()),
      torques_(hubs_.size(), 0.0),
      power_first_half_(hubs_.size(), 0.0) {}

void ShellCoupling::apply(sph::ParticleSet& particles, std::vector<shells::ShellModel>& parts, double dt) {
  std::fill(loads_.begin(), loads_.end(), ShellLoad{});
  time_step_spring_ = 0.0;
  for (Pair& c : contacts_) {
    const ShellLoad load = c.contact.apply(particles, parts[c.part], dt);
    loads_[c.part] += load;
    if (c.contact.params().penalty.stiffness == Stiffness::time_step) time_step_spring_ += load.spring_energy;
  }
  std::fill(torques_.begin(), torques_.end(), 0.0);
  for (const Pair& c : contacts_) {
    const Hub& hub = hubs_[c.part];
    if (hub.omega == 0.0) continue;
    const auto x = parts[c.part].positions();
    const auto& f = c.contact.node_forces();
    double t = 0.0;
    for (std::size_t a = 0; a < f.size(); ++a) t += (x[a] - hub.centre).cross(f[a]).dot(hub.axis);
    torques_[c.part] += t;
  }
}

void ShellCoupling::store_half_step_power(const std::vector<shells::ShellModel>& parts) {
  // Trapezoid rule for the work on the nodes: f_n . v_{n+1/2} here, the
  // second half f_{n+1} . v_{n+1/2} (the load's power) in end_step.
  std::fill(power_first_half_.begin(), power_first_half_.end(), 0.0);
  for (const Pair& c : contacts_) {
    const auto v = parts[c.part].velocities();
    const auto& f = c.contact.node_forces();
    double p = 0.0;
    for (std::size_t a = 0; a < f.size(); ++a) p += f[a].dot(v[a]);
    power_first_half_[c.part] += p;
  }
}

void ShellCoupling::end_step(double dt, double time) {
  for (std::size_t k = 0; k < hubs_.size(); ++k) {
    const ShellLoad& L = loads_[k];
    ShellPartRecord& R = records_[k];
    R.impulse += L.force * dt;
    R.normal_impulse += L.normal_force * dt;
    R.contact_work += 0.5 * dt * (power_first_half_[k] + L.power);
    R.peak_normal_force = std::max(R.peak_normal_force, L.normal_force);
    if (L.max_penetration > R.max_penetration) {
      R.max_penetration = L.max_penetration;
      R.max_penetration_time = time;
      R.max_penetration_point = L.deepest_point;
    }
    R.max_far_side = std::max(R.max_far_side, L.n_far_side);
    const Hub& hub = hubs_[k];
    if (hub.omega != 0.0) {
      // The hub's angle at the evaluation (end of the step), from t = 0.
      const Vec3 e_r = Eigen::AngleAxisd(hub.omega * time, hub.axis) * hub.radial;
      const Vec3 e_t = hub.axis.cross(e_r);
      R.spinning_frame_impulse += dt * Vec3(L.force.dot(e_r), L.force.dot(e_t), L.force.dot(hub.axis));
      R.angular_impulse += torques_[k] * dt;
    }
  }
}

namespace {
/// The fields of a record, in one place for saving and restoring.
template <class Record, class F>
void for_each_record_value(Record& R, F&& f) {
  for (int i = 0; i < 3; ++i) f(R.impulse[i]);
  f(R.normal_impulse);
  f(R.contact_work);
  f(R.peak_normal_force);
  f(R.max_penetration);
  f(R.max_penetration_time);
  for (int i = 0; i < 3; ++i) f(R.max_penetration_point[i]);
  f(R.angular_impulse);
  for (int i = 0; i < 3; ++i) f(R.spinning_frame_impulse[i]);
}
}  // namespace

void ShellCoupling::save_state(shells::NamedArrays& out) const {
  std::vector<double> records;
  for (const ShellPartRecord& R : records_) {
    for_each_record_value(R, [&](double v) { records.push_back(v); });
    records.push_back(static_cast<double>(R.max_far_side));
  }
  out.emplace_back("contact_records", std::move(records));
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    contacts_[c].contact.save_state("contact" + std::to_string(c) + ".", out);
}

void ShellCoupling::restore_state(const shells::NamedArrays& saved) {
  const std::vector<double>& records = shells::find_array(saved, "contact_records");
  std::size_t width = 1;  // the values of a record and its max_far_side
  ShellPartRecord fields;
  for_each_record_value(fields, [&](double) { ++width; });
  if (records.size() != width * records_.size())
    throw std::invalid_argument("saved shell array 'contact_records' is for another number of parts");
  std::size_t k = 0;
  for (ShellPartRecord& R : records_) {
    for_each_record_value(R, [&](double& v) { v = records[k++]; });
    R.max_far_side = static_cast<std::size_t>(records[k++]);
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    contacts_[c].contact.restore_state("contact" + std::to_string(c) + ".", saved);
}

double ShellCoupling::contact_work() const {
  double w = 0.0;
  for (const auto& r : records_) w += r.contact_work;
  return w;
}

void ShellCoupling::set_reference_dt(double dt_ref) {
  for (Pair& c : contacts_) c.contact.set_reference_dt(dt_ref);
}

ShellLoad ShellCoupling::total_load() const {
  ShellLoad total;
  for (const ShellLoad& l : loads_) total += l;
  return total;
}

std::size_t ShellCoupling::bytes() const {
  std::size_t b = 0;
  for (const auto& c : contacts_) b += c.contact.bytes();
  b += loads_.capacity() * sizeof(ShellLoad) + records_.capacity() * sizeof(ShellPartRecord) +
       hubs_.capacity() * sizeof(Hub) + torques_.capacity() * sizeof(double);
  return b;
}

}  // namespace foisph::contact
