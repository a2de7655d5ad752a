#include "adapt/attribute_rules.h"

#include <cstring>

namespace xstiff {
namespace {

constexpr const char* kDisplay = "display only";
constexpr const char* kActuation =
    "actuation only (xstiff turns a model's own actuators off unless a scenario keeps them)";
constexpr const char* kGravcomp =
    "gravity compensation is the controller's job (MuJoCo 2.2.2 has no equivalent): without it gravity acts "
    "fully on this body when a scenario turns gravity on; with gravity: false nothing changes";
constexpr const char* kHistory = "actuator or sensor history (xstiff turns actuators off and records its own signals)";

const AttributeRule kRules[] = {
    // cameras and lights: what a picture looks like, not the physics
    {"camera", "resolution", RuleAction::kDrop, kDisplay},
    {"camera", "orthographic", RuleAction::kDrop, kDisplay},
    {"camera", "sensorsize", RuleAction::kDrop, kDisplay},
    {"camera", "focal", RuleAction::kDrop, kDisplay},
    {"camera", "focalpixel", RuleAction::kDrop, kDisplay},
    {"camera", "principal", RuleAction::kDrop, kDisplay},
    {"camera", "principalpixel", RuleAction::kDrop, kDisplay},
    {"light", "type", RuleAction::kDrop, kDisplay},
    {"light", "bulbradius", RuleAction::kDrop, kDisplay},
    {"light", "intensity", RuleAction::kDrop, kDisplay},
    {"light", "range", RuleAction::kDrop, kDisplay},
    {"light", "texture", RuleAction::kDrop, kDisplay},
    {"material", "metallic", RuleAction::kDrop, kDisplay},
    {"material", "roughness", RuleAction::kDrop, kDisplay},
    {"layer", "", RuleAction::kDrop, kDisplay},
    {"texture", "colorspace", RuleAction::kDrop, kDisplay},
    {"texture", "nchannel", RuleAction::kDrop, kDisplay},
    {"global", "cameraid", RuleAction::kDrop, kDisplay},
    {"global", "bvactive", RuleAction::kDrop, kDisplay},
    {"global", "ellipsoidinertia", RuleAction::kDrop, kDisplay},
    {"rgba", "frustum", RuleAction::kDrop, kDisplay},
    {"rgba", "bv", RuleAction::kDrop, kDisplay},
    {"rgba", "bvactive", RuleAction::kDrop, kDisplay},
    {"scale", "frustum", RuleAction::kDrop, kDisplay},
    // actuators: their gains and timing (the force law of kp/kv is mapped, see mjcf_adapt.cc)
    {"*", "actearly", RuleAction::kDrop, kActuation},
    {"*", "dampratio", RuleAction::kDrop, kActuation},
    {"*", "inheritrange", RuleAction::kDrop, kActuation},
    {"joint", "actuatorfrcrange", RuleAction::kDrop, kActuation},
    {"joint", "actuatorfrclimited", RuleAction::kDrop, kActuation},
    {"position", "timeconst", RuleAction::kDrop, kActuation},
    {"fixed", "actuatorfrcrange", RuleAction::kDrop, kActuation},
    {"fixed", "actuatorfrclimited", RuleAction::kDrop, kActuation},
    {"spatial", "actuatorfrcrange", RuleAction::kDrop, kActuation},
    {"spatial", "actuatorfrclimited", RuleAction::kDrop, kActuation},
    // 3.3's actuator and sensor histories (delays): xstiff records its own signals
    {"*", "nsample", RuleAction::kDrop, kHistory},
    {"*", "interp", RuleAction::kDrop, kHistory},
    {"*", "delay", RuleAction::kDrop, kHistory},
    // collision detail that does not change a model's inertia or joints
    {"mesh", "maxhullvert", RuleAction::kDrop, "collision-hull detail (2.2.2 uses the full convex hull)"},
    {"flag", "nativeccd", RuleAction::kDrop, "collision algorithm choice"},
    {"flag", "multiccd", RuleAction::kDrop, "collision algorithm choice"},
    {"flag", "island", RuleAction::kDrop, "solver performance option"},
    {"flag", "midphase", RuleAction::kDrop, "collision performance option"},
    {"flag", "eulerdamp", RuleAction::kDrop, "Euler integrator detail (an xstiff scenario sets its own integrator, RK4 by default)"},
    {"size", "memory", RuleAction::kDrop, "arena size of MuJoCo 3.x; 2.2.2 sizes its own stack (nstack)"},
    {"option", "ls_iterations", RuleAction::kDrop, "solver tuning"},
    {"option", "ls_tolerance", RuleAction::kDrop, "solver tuning"},
    {"option", "ccd_iterations", RuleAction::kDrop, "collision tuning"},
    {"option", "ccd_tolerance", RuleAction::kDrop, "collision tuning"},
    {"option", "sdf_iterations", RuleAction::kDrop, "collision tuning"},
    {"option", "sdf_initpoints", RuleAction::kDrop, "collision tuning"},
    {"compiler", "usethread", RuleAction::kDrop, "compiler performance option"},
    {"compiler", "saveinertial", RuleAction::kDrop, "compiler output option"},
    // gravity compensation: 3.x's stand-in for the robot controller's (a passive force -m·g on
    // the body); with it dropped gravity acts fully, as xstiff's gravity-on runs and
    // gravity_aware assume; with gravity off (the byo scenarios) it changes nothing
    {"body", "gravcomp", RuleAction::kDrop, kGravcomp},
    {"joint", "actuatorgravcomp", RuleAction::kDrop, kGravcomp},
    // dynamics 2.2.2 has no equivalent for: refused, never silently changed
    {"mesh", "inertia", RuleAction::kRefuse, "mesh inertia modes change body inertias; MuJoCo 2.2.2 has only the solid-volume mode"},
    {"compiler", "alignfree", RuleAction::kRefuse, "changes free-body frames; MuJoCo 2.2.2 has no equivalent"},
    {"frame", "", RuleAction::kRefuse, "<frame> is not in MuJoCo 2.2.2: move its pose into its children"},
    {"replicate", "", RuleAction::kRefuse, "<replicate> is not in MuJoCo 2.2.2: write the copies out"},
    {"flexcomp", "", RuleAction::kRefuse, "flexes are not in MuJoCo 2.2.2"},
    {"flex", "", RuleAction::kRefuse, "flexes are not in MuJoCo 2.2.2"},
    {"extension", "", RuleAction::kRefuse, "engine plugins are not in MuJoCo 2.2.2"},
    {"plugin", "", RuleAction::kRefuse, "engine plugins are not in MuJoCo 2.2.2"},
};

}  // namespace

const AttributeRule* FindAttributeRule(const std::string& element, const std::string& attribute) {
  for (const AttributeRule& rule : kRules) {
    if ((std::strcmp(rule.element, "*") == 0 || element == rule.element) && attribute == rule.attribute) return &rule;
  }
  return nullptr;
}

}  // namespace xstiff
