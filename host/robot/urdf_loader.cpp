#include "robot/urdf_loader.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

namespace hri::robot {
namespace {

// Collects urdfdom's console_bridge messages during one parse so they can go into our error.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

// Installs the capturing handler for its lifetime (URDF loading is set-up code, single-threaded).
class ScopedCapture {
 public:
  ScopedCapture() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(&handler_);
  }
  ~ScopedCapture() { console_bridge::useOutputHandler(previous_); }
  ScopedCapture(const ScopedCapture&) = delete;
  ScopedCapture& operator=(const ScopedCapture&) = delete;
  const std::string& errors() const { return handler_.errors; }

 private:
  CapturingOutputHandler handler_;
  console_bridge::OutputHandler* previous_;
};

Frame toFrame(const urdf::Pose& pose) {
  Frame f;
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  f.rotation = quat.normalized().toRotationMatrix();
  f.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return f;
}

struct ExtraLimits {
  double acceleration = std::numeric_limits<double>::quiet_NaN();
  double jerk = std::numeric_limits<double>::quiet_NaN();
  bool present = false;
};

// Reads <hri_limits> of every joint. Returns an error message or "".
std::string readExtraLimits(const std::string& xml, std::map<std::string, ExtraLimits>& out) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return "XML error at line " + std::to_string(doc.ErrorLineNum()) + ": " +
           (doc.ErrorStr() ? doc.ErrorStr() : "unknown");
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return "no <robot> element";
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    const tinyxml2::XMLElement* extra = joint->FirstChildElement("hri_limits");
    if (!name || !extra) continue;
    ExtraLimits limits;
    limits.present = true;
    for (const char* key : {"acceleration", "jerk"}) {
      double& value = std::string(key) == "acceleration" ? limits.acceleration : limits.jerk;
      const char* text = extra->Attribute(key);
      if (!text) continue;
      if (extra->QueryDoubleAttribute(key, &value) != tinyxml2::XML_SUCCESS) {
        return "joint '" + std::string(name) + "': <hri_limits " + key + "=\"" + text +
               "\"> is not a number";
      }
    }
    out[name] = limits;
  }
  return {};
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& model, const std::map<std::string, ExtraLimits>& extra,
               const UrdfLoadOptions& options)
      : model_(model), extra_(extra), options_(options) {}

  std::string build(RobotDescription& d) {
    urdf::LinkConstSharedPtr base =
        options_.base_link.empty() ? model_.getRoot() : model_.getLink(options_.base_link);
    if (!base) return "base link '" + options_.base_link + "' not found";
    urdf::LinkConstSharedPtr tip;
    if (options_.tip_link.empty()) {
      std::vector<urdf::LinkConstSharedPtr> leaves;
      collectLeaves(base, leaves);
      if (leaves.size() != 1) {
        std::string names;
        for (const auto& l : leaves) names += (names.empty() ? "'" : ", '") + l->name + "'";
        return "the tree below link '" + base->name + "' has " + std::to_string(leaves.size()) +
               " leaf links (" + names + "): name the tip link";
      }
      tip = leaves.front();
    } else {
      tip = model_.getLink(options_.tip_link);
      if (!tip) return "tip link '" + options_.tip_link + "' not found";
    }
    // The chain from tip up to base.
    std::vector<urdf::LinkConstSharedPtr> chain;
    for (urdf::LinkConstSharedPtr l = tip; l; l = l->getParent()) {
      chain.insert(chain.begin(), l);
      if (l == base) break;
    }
    if (chain.front() != base) {
      return "tip link '" + tip->name + "' is not below base link '" + base->name + "'";
    }
    chain_name_ = base->name + "' -> '" + tip->name;
    d.name = model_.getName();
    d.base_link = base->name;
    d.tip_link = tip->name;
    d.link_names = {base->name};

    Frame pending;  // frame of the current chain link in the frame of the last moving link
    int moving_link = 0;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const urdf::LinkConstSharedPtr& link = chain[k];
      if (k > 0) {
        const urdf::Joint& joint = *link->parent_joint;
        const Frame origin = pending * toFrame(joint.parent_to_joint_origin_transform);
        if (joint.type == urdf::Joint::FIXED) {
          pending = origin;
        } else {
          JointDescription j;
          std::string problem = makeJoint(joint, origin, j);
          if (!problem.empty()) return problem;
          d.joints.push_back(std::move(j));
          d.link_names.push_back(link->name);
          ++moving_link;
          pending = Frame{};
        }
      }
      const urdf::LinkConstSharedPtr next = k + 1 < chain.size() ? chain[k + 1] : nullptr;
      std::string problem = addShapes(*link, moving_link, pending, next, d.capsules);
      if (!problem.empty()) return problem;
    }
    d.tool = pending;
    return {};
  }

 private:
  static void collectLeaves(const urdf::LinkConstSharedPtr& link,
                            std::vector<urdf::LinkConstSharedPtr>& leaves) {
    if (link->child_links.empty()) {
      leaves.push_back(link);
      return;
    }
    for (const auto& child : link->child_links) collectLeaves(child, leaves);
  }

  std::string makeJoint(const urdf::Joint& joint, const Frame& origin, JointDescription& j) const {
    const std::string where = "joint '" + joint.name + "': ";
    j.name = joint.name;
    j.origin = origin;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::kPrismatic;
        break;
      default:
        return where + "type must be revolute, continuous, prismatic or fixed";
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) return where + "<axis> is zero or not finite";
    j.axis = axis.normalized();
    if (!joint.limits) return where + "no <limit> element (velocity limit needed)";
    JointLimits& l = j.limits;
    l.velocity = joint.limits->velocity;
    l.effort = joint.limits->effort;
    if (joint.type == urdf::Joint::CONTINUOUS) {
      l.lower = -std::numeric_limits<double>::infinity();
      l.upper = std::numeric_limits<double>::infinity();
    } else {
      l.lower = joint.limits->lower;
      l.upper = joint.limits->upper;
      if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || !(l.lower < l.upper)) {
        return where + "<limit lower=\"" + std::to_string(l.lower) + "\" upper=\"" +
               std::to_string(l.upper) + "\"> is not an interval with lower < upper";
      }
    }
    if (!std::isfinite(l.velocity) || l.velocity <= 0.0) {
      return where + "<limit velocity=\"" + std::to_string(l.velocity) + "\"> must be > 0";
    }
    const auto it = extra_.find(joint.name);
    if (it == extra_.end()) {
      return where + "no <hri_limits acceleration=\"...\" jerk=\"...\"/> element";
    }
    l.acceleration = it->second.acceleration;
    l.jerk = it->second.jerk;
    if (!std::isfinite(l.acceleration) || l.acceleration <= 0.0) {
      return where + "<hri_limits acceleration> missing or not > 0";
    }
    if (!std::isfinite(l.jerk) || l.jerk <= 0.0) {
      return where + "<hri_limits jerk> missing or not > 0";
    }
    return {};
  }

  // Shapes of `link` (pose `offset` in moving link `moving_link`) and of everything hanging off it
  // through fixed joints, except the chain's next link `next`.
  std::string addShapes(const urdf::Link& link, int moving_link, const Frame& offset,
                        const urdf::LinkConstSharedPtr& next,
                        std::vector<LinkCapsule>& capsules) const {
    for (std::size_t c = 0; c < link.collision_array.size(); ++c) {
      const urdf::Collision& collision = *link.collision_array[c];
      const std::string where =
          "link '" + link.name + "' <collision> #" + std::to_string(c + 1) + ": ";
      if (!collision.geometry) return where + "no <geometry>";
      const Frame pose = offset * toFrame(collision.origin);
      LinkCapsule capsule;
      capsule.link = moving_link;
      switch (collision.geometry->type) {
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*collision.geometry);
          capsule.a = capsule.b = pose.translation;
          capsule.radius = s.radius;
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(*collision.geometry);
          if (!std::isfinite(cyl.length) || cyl.length < 0.0) {
            return where + "<cylinder length> must be >= 0";
          }
          const Eigen::Vector3d half(0.0, 0.0, 0.5 * cyl.length);
          capsule.a = pose.apply(-half);
          capsule.b = pose.apply(half);
          capsule.radius = cyl.radius;
          break;
        }
        case urdf::Geometry::BOX:
          return where + "<box> is not supported (use <cylinder> = capsule or <sphere>)";
        default:
          return where + "<mesh> is not supported (use <cylinder> = capsule or <sphere>)";
      }
      if (!std::isfinite(capsule.radius) || capsule.radius <= 0.0) {
        return where + "radius must be > 0";
      }
      capsules.push_back(capsule);
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (next && joint->child_link_name == next->name) continue;
      const urdf::LinkConstSharedPtr child = model_.getLink(joint->child_link_name);
      if (joint->type != urdf::Joint::FIXED) {
        if (options_.ignore_moving_side_branches) continue;
        return "joint '" + joint->name + "' moves link '" + joint->child_link_name +
               "' off the chain '" + chain_name_ +
               "': only fixed side branches are supported (or set ignore_moving_side_branches)";
      }
      std::string problem =
          addShapes(*child, moving_link, offset * toFrame(joint->parent_to_joint_origin_transform),
                    nullptr, capsules);
      if (!problem.empty()) return problem;
    }
    return {};
  }

  const urdf::ModelInterface& model_;
  const std::map<std::string, ExtraLimits>& extra_;
  const UrdfLoadOptions& options_;
  std::string chain_name_;  // "base' -> 'tip", for messages
};

}  // namespace

bool loadUrdfString(const std::string& xml, RobotDescription& out, std::string* error,
                    const UrdfLoadOptions& options, const std::string& source_name) {
  auto fail = [&](const std::string& what) {
    if (error) *error = source_name + ": " + what;
    return false;
  };
  // tinyxml2 first: it names the line of an XML syntax error, urdfdom does not.
  std::map<std::string, ExtraLimits> extra;
  std::string problem = readExtraLimits(xml, extra);
  if (!problem.empty()) return fail(problem);
  urdf::ModelInterfaceSharedPtr model;
  {
    ScopedCapture capture;
    model = urdf::parseURDF(xml);
    // urdfdom drops some broken elements (e.g. a <collision> with radius="abc") with only an
    // error message and still returns a model: any error message fails the load.
    if (!model || !capture.errors().empty()) {
      return fail("urdfdom could not parse the file" +
                  (capture.errors().empty() ? std::string() : ": " + capture.errors()));
    }
  }
  RobotDescription d;
  problem = ChainBuilder(*model, extra, options).build(d);
  if (problem.empty()) problem = validateDescription(d);
  if (!problem.empty()) return fail(problem);
  out = std::move(d);
  return true;
}

bool loadUrdfFile(const std::string& path, RobotDescription& out, std::string* error,
                  const UrdfLoadOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open file";
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (!file.good() && !file.eof()) {
    if (error) *error = path + ": read error";
    return false;
  }
  return loadUrdfString(text.str(), out, error, options, path);
}

}  // namespace hri::robot
