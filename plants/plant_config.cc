#include "plants/plant_config.h"

#include <sstream>
#include <string>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

void Require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (!ok) {
    std::ostringstream text;
    text << "PlantConfig." << field << " = " << value << ": it must be " << rule << ".";
    throw InputError(text.str());
  }
}

}  // namespace

void ValidatePlantConfig(const PlantConfig& c) {
  Require(c.integrator.max_step > 0.0 && c.integrator.max_step <= 0.01, "integrator.max_step",
          "in (0, 0.01] s", c.integrator.max_step);
  Require(c.integrator.accuracy > 0.0 && c.integrator.accuracy < 1.0, "integrator.accuracy",
          "in (0, 1)", c.integrator.accuracy);
  Require(c.gravity_magnitude >= 0.0, "gravity_magnitude", ">= 0 m/s^2", c.gravity_magnitude);
  Require(c.contact.stiffness > 0.0, "contact.stiffness", "> 0 Pa", c.contact.stiffness);
  Require(c.contact.dissipation >= 0.0, "contact.dissipation", ">= 0 s/m",
          c.contact.dissipation);
  Require(c.contact.friction >= 0.0, "contact.friction", ">= 0", c.contact.friction);
  Require(c.contact.tangential_stiffness > 0.0, "contact.tangential_stiffness", "> 0 N/m",
          c.contact.tangential_stiffness);
  Require(c.contact.tangential_damping >= 0.0, "contact.tangential_damping", ">= 0 N s/m",
          c.contact.tangential_damping);
  if (c.cart.enabled) {
    Require(c.cart.mass > 0.0, "cart.mass", "> 0 kg", c.cart.mass);
    Require(c.cart.friction >= 0.0, "cart.friction", ">= 0", c.cart.friction);
    Require(c.cart.transition_velocity > 0.0, "cart.transition_velocity", "> 0 m/s",
            c.cart.transition_velocity);
    Require(c.cart.rope_rest_length > 0.0, "cart.rope_rest_length", "> 0 m",
            c.cart.rope_rest_length);
    Require(c.cart.rope_stiffness > 0.0, "cart.rope_stiffness", "> 0 N/m", c.cart.rope_stiffness);
    Require(c.cart.rope_damping >= 0.0, "cart.rope_damping", ">= 0 N s/m", c.cart.rope_damping);
  }
  Terrain{c.terrain};  // InputError on a bad slope or step
  ValidateModelError(c.model_error);
  if (c.engine == PlantEngine::kMujoco && (!c.terrain.flat() || !c.model_error.identity())) {
    throw InputError("a terrain (--slope, --step) and a model error (--plant-scale) are simulated on the Simbody plant "
                     "only: use --engine simbody");
  }
  if (c.engine == PlantEngine::kMujoco) {
    if (c.integrator.kind == PlantIntegrator::kRungeKuttaMerson) {
      throw InputError("PlantConfig.integrator.kind = RungeKuttaMerson is Simbody's; on MuJoCo use "
                       "SemiExplicitEuler (MuJoCo's Euler) or RungeKutta4.");
    }
    Require(c.mujoco.timeconst > 0.0, "mujoco.timeconst", "> 0 s", c.mujoco.timeconst);
    Require(c.mujoco.dampratio > 0.0, "mujoco.dampratio", "> 0", c.mujoco.dampratio);
    Require(c.mujoco.solimp[0] > 0.0 && c.mujoco.solimp[0] < 1.0, "mujoco.solimp[0]", "in (0, 1)",
            c.mujoco.solimp[0]);
    Require(c.mujoco.solimp[1] >= c.mujoco.solimp[0] && c.mujoco.solimp[1] < 1.0, "mujoco.solimp[1]",
            "in [solimp[0], 1)", c.mujoco.solimp[1]);
    Require(c.mujoco.solimp[2] > 0.0, "mujoco.solimp[2]", "> 0 m", c.mujoco.solimp[2]);
  }
  if (c.box.enabled) {
    Require(c.box.mass > 0.0, "box.mass", "> 0 kg", c.box.mass);
    Require(c.box.start >= 0.0, "box.start", ">= 0 s", c.box.start);
    Require(c.box.duration >= 0.0, "box.duration", ">= 0 s", c.box.duration);
    Require(c.box.size.minCoeff() > 0.0, "box.size", "> 0 m in every direction",
            c.box.size.minCoeff());
  }
}

PlantEngine ParsePlantEngine(const std::string& name) {
  if (name == "simbody") return PlantEngine::kSimbody;
  if (name == "mujoco") return PlantEngine::kMujoco;
  throw InputError("unknown physics engine '" + name + "'; valid engines: simbody, mujoco");
}

const char* PlantEngineName(PlantEngine engine) {
  return engine == PlantEngine::kMujoco ? "mujoco" : "simbody";
}

}  // namespace braver
