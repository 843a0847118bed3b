#pragma once
// The one interface every controller implements (architecture.md "Interfaces"). The simulator calls
// Compute() on every inner-loop tick; `outer_tick` says the outer (position) loop is due on this
// tick, so cascaded controllers run their position law at the outer rate and their attitude law at
// the inner rate, while single-rate controllers may ignore the flag. Every controller returns the
// same Command (U1 and body torques), which goes through the one mixer, so all are compared on
// equal terms.

#include <memory>
#include <string_view>

#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

// What the controller is allowed to see of the vehicle: truth or the estimator's output.
struct StateEstimate {
  Vec3 p_W = Vec3::Zero();    // m
  Vec3 v_W = Vec3::Zero();    // m/s
  Vec3 euler = Vec3::Zero();  // (phi, theta, psi) rad
  Vec3 w_B = Vec3::Zero();    // body rates rad/s
};

struct ControlInput {
  double t = 0.0;          // s
  bool outer_tick = true;  // the outer loop is due on this inner tick
  StateEstimate state;
  Reference ref;
  ChannelDisturbance dhat;  // observer output; zero when no observer is attached
  // δ̂: the bound on |d − d̂| the observer's tracking lag implies (spec §11.3); zero without one.
  ChannelDisturbance dhat_error_bound;
};

// Fixed at construction: the controller's model of the airframe (which may differ from the truth,
// D5) and its loop periods.
struct ControllerContext {
  QuadrotorParams model;
  double inner_dt_s = 0.002;
  double outer_dt_s = 0.01;
};

class Controller {
 public:
  virtual ~Controller() = default;

  // Must not allocate or do I/O.
  Command Compute(const ControlInput& input) { return DoCompute(input); }
  // Restores the state of a freshly constructed controller.
  void Reset() { DoReset(); }
  std::unique_ptr<Controller> Clone() const { return DoClone(); }
  std::string_view name() const { return DoName(); }

 private:
  virtual Command DoCompute(const ControlInput& input) = 0;
  virtual void DoReset() = 0;
  virtual std::unique_ptr<Controller> DoClone() const = 0;
  virtual std::string_view DoName() const = 0;
};

}  // namespace rotorlab
