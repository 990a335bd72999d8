#pragma once
// The energy a power that the step's one evaluation gives adds over the
// step, by the rule the particle integrator applies to the rates and the
// contact forces: leapfrog evaluates at the step's midpoint (P dt),
// velocity Verlet at its end (the trapezoid with the step's start, the
// previous evaluation). Used for the losses of the energy budget (contact
// dampers, friction, artificial viscosity), so that they add up as the
// kinetic and internal energy they come out of.

namespace foisph::cases {

class StepPower {
 public:
  /// at_step_end: the evaluation is at the end of the step (velocity Verlet).
  explicit StepPower(bool at_step_end) : at_step_end_(at_step_end) {}
  /// The power of this evaluation, W.
  void evaluated(double power) {
    previous_ = current_;
    current_ = power;
  }
  /// The power of the last evaluation, W: a restart carries it (RunState),
  /// since velocity Verlet's first step after it needs it as the step's start.
  double last() const { return current_; }
  void restore(double last_power) { current_ = last_power; }
  /// The energy over the step of length dt whose evaluation was the last, J.
  double energy(double dt) const { return at_step_end_ ? 0.5 * dt * (previous_ + current_) : dt * current_; }

 private:
  bool at_step_end_;
  double previous_ = 0.0, current_ = 0.0;
};

/// The loss powers of one contact stage's last evaluation, W: what a
/// restart carries so that the first step after it books the same energy.
struct ContactLossPowers {
  double damper = 0.0, friction = 0.0;
};

/// A contact stage's losses for the energy budget: the dampers' and the
/// friction's power at each evaluation, booked as energy at each step's end.
class ContactLosses {
 public:
  explicit ContactLosses(bool at_step_end) : damper_(at_step_end), friction_(at_step_end) {}
  void evaluated(double damper_power, double friction_power) {
    damper_.evaluated(damper_power);
    friction_.evaluated(friction_power);
  }
  /// Adds the step's damper and friction energy (J) to the two totals and
  /// keeps this evaluation's powers in `last` for a restart.
  void book(double dt, double& damper_energy, double& friction_energy, ContactLossPowers& last) const {
    damper_energy += damper_.energy(dt);
    friction_energy += friction_.energy(dt);
    last = {damper_.last(), friction_.last()};
  }
  void restore(const ContactLossPowers& last) {
    damper_.restore(last.damper);
    friction_.restore(last.friction);
  }

 private:
  StepPower damper_, friction_;
};

}  // namespace foisph::cases
