#include <memory>
#include <variant>

#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/disturbance/paper_random_disturbance.h"
#include "rotorlab/disturbance/payload_disturbance.h"
#include "rotorlab/disturbance/rotor_loss_disturbance.h"
#include "rotorlab/disturbance/sensor_fault_disturbances.h"
#include "rotorlab/disturbance/step_force_disturbance.h"
#include "rotorlab/disturbance/wind_disturbance.h"

namespace rotorlab {
namespace {

// One operator() per DisturbanceParams alternative and no catch-all, so a new kind that is not
// handled here fails to compile.
struct Maker {
  const QuadrotorParams& plant;
  int index;

  std::unique_ptr<Disturbance> operator()(const PaperRandomParams& p) const {
    return std::make_unique<PaperRandomDisturbance>(p, plant, index);
  }
  std::unique_ptr<Disturbance> operator()(const WindParams& p) const {
    return std::make_unique<WindDisturbance>(p, index);
  }
  std::unique_ptr<Disturbance> operator()(const StepForceParams& p) const {
    return std::make_unique<StepForceDisturbance>(p);
  }
  std::unique_ptr<Disturbance> operator()(const PayloadParams& p) const {
    return std::make_unique<PayloadDisturbance>(p);
  }
  std::unique_ptr<Disturbance> operator()(const RotorLossParams& p) const {
    return std::make_unique<RotorLossDisturbance>(p);
  }
  std::unique_ptr<Disturbance> operator()(const ParameterMismatchParams&) const {
    return nullptr;  // not time-varying: see ApplyParameterMismatch
  }
  std::unique_ptr<Disturbance> operator()(const GpsOutageParams& p) const {
    return std::make_unique<GpsOutageDisturbance>(p);
  }
  std::unique_ptr<Disturbance> operator()(const AccelBiasStepParams& p) const {
    return std::make_unique<AccelBiasStepDisturbance>(p);
  }
};

}  // namespace

std::unique_ptr<Disturbance> MakeDisturbance(const DisturbanceParams& params,
                                             const QuadrotorParams& plant, int index) {
  return std::visit(Maker{plant, index}, params);
}

}  // namespace rotorlab
