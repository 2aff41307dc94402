#include "robot/panda.hpp"

#include "robot/panda_urdf_text.hpp"  // generated: kPandaUrdfText
#include "robot/urdf_loader.hpp"

namespace hri::robot::panda {

const std::string& urdfText() {
  static const std::string text(generated::kPandaUrdfText);
  return text;
}

bool loadDescription(RobotDescription& out, std::string* error) {
  UrdfLoadOptions options;
  options.base_link = "panda_link0";
  options.tip_link = "panda_hand_tcp";
  return loadUrdfString(urdfText(), out, error, options, "panda.urdf (embedded)");
}

}  // namespace hri::robot::panda
