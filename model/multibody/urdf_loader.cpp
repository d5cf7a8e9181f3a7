#include "multibody/urdf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>

#include "multibody/model_error.hpp"
#include "multibody/urdf_file.hpp"

namespace vh {
namespace {

std::string attribute(const TiXmlElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value ? value : "";
}

std::string where(const std::string& path, const TiXmlElement* e) {
  return "URDF '" + path + "', line " + std::to_string(e->Row()) + ", <" + e->Value() + ">";
}

// urdfdom drops what it cannot read inside a <link> (an <origin>, a <mass>, a geometry) with only
// a message on stderr and keeps the link, with a zero mass or without the collision shape. So the
// numbers of a link are checked here first, naming the element, the attribute and its text.
struct NumberAttribute {
  const char* element;
  const char* attribute;
  int count;
  bool required;
};
constexpr NumberAttribute kLinkNumbers[] = {
    {"origin", "xyz", 3, false},    {"origin", "rpy", 3, false}, {"mass", "value", 1, true},
    {"inertia", "ixx", 1, true},    {"inertia", "ixy", 1, true}, {"inertia", "ixz", 1, true},
    {"inertia", "iyy", 1, true},    {"inertia", "iyz", 1, true}, {"inertia", "izz", 1, true},
    {"sphere", "radius", 1, true},  {"box", "size", 3, true},    {"cylinder", "radius", 1, true},
    {"cylinder", "length", 1, true}};

bool isNumberList(const char* text, int count) {
  int found = 0;
  const char* p = text;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (*p == '\0') break;
    char* end = nullptr;
    std::strtod(p, &end);
    if (end == p || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
      return false;
    ++found;
    p = end;
  }
  return found == count;
}

void checkLinkNumbers(const std::string& path, const TiXmlElement* e) {
  for (const NumberAttribute& n : kLinkNumbers) {
    if (std::string(e->Value()) != n.element) continue;
    const char* text = e->Attribute(n.attribute);
    if (!text && !n.required) continue;
    if (!text) throw ModelError(where(path, e) + " has no " + n.attribute + " attribute");
    if (!isNumberList(text, n.count))
      throw ModelError(
          where(path, e) + " " + n.attribute + "='" + text + "' is not " +
          (n.count == 1 ? std::string("a number") : std::to_string(n.count) + " numbers"));
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    checkLinkNumbers(path, c);
}

// urdfdom reports why it rejects a file only through console_bridge (stderr); these checks
// catch the common structural mistakes first so that the error names the element.
void checkStructure(const std::string& path, const std::string& text) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    throw ModelError("URDF '" + path + "' is not well-formed XML: " + doc.ErrorDesc() + " (line " +
                     std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()) +
                     ")");
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw ModelError("URDF '" + path + "' has no <robot> root element");
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const std::string name = attribute(l, "name");
    if (name.empty()) throw ModelError(where(path, l) + " has no name attribute");
    if (!links.insert(name).second)
      throw ModelError(where(path, l) + " name '" + name + "' is used twice");
    checkLinkNumbers(path, l);
  }
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const std::string name = attribute(j, "name");
    if (name.empty()) throw ModelError(where(path, j) + " has no name attribute");
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* r = j->FirstChildElement(role);
      const std::string link = r ? attribute(r, "link") : "";
      if (link.empty())
        throw ModelError(where(path, j) + " '" + name + "' has no <" + role + " link=...>");
      if (!links.count(link))
        throw ModelError(where(path, j) + " '" + name + "': " + role + " link '" + link +
                         "' does not exist");
    }
  }
}

SE3 toSE3(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return {quat.normalized().toRotationMatrix(),
          Vector3(pose.position.x, pose.position.y, pose.position.z)};
}

std::string fmtNumber(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

// The link's inertia in the link frame, checked for physical consistency.
Inertia linkInertia(const std::string& path, const urdf::Link& link) {
  Inertia y;
  if (!link.inertial) return y;
  const urdf::Inertial& in = *link.inertial;
  const std::string what = "URDF '" + path + "', link '" + link.name + "': ";
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    throw ModelError(what + "mass " + fmtNumber(in.mass) + " is not a finite non-negative number");
  Matrix3 i_frame;
  i_frame << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!i_frame.allFinite()) throw ModelError(what + "inertia has a non-finite entry");
  const SE3 link_M_inertial = toSE3(in.origin);
  y.mass = in.mass;
  y.com = link_M_inertial.p;
  y.inertia_com = link_M_inertial.R * i_frame * link_M_inertial.R.transpose();
  if (in.mass == 0.0) {
    if (!i_frame.isZero(0.0))
      throw ModelError(what + "mass 0 with a non-zero inertia (ixx=" + fmtNumber(in.ixx) + ")");
    return y;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(i_frame);
  const Vector3 moments = eig.eigenvalues();  // ascending
  if (moments[0] <= 0.0) {
    throw ModelError(what + "inertia is not positive definite (ixx=" + fmtNumber(in.ixx) +
                     " iyy=" + fmtNumber(in.iyy) + " izz=" + fmtNumber(in.izz) +
                     ", smallest principal moment " + fmtNumber(moments[0]) + ")");
  }
  // A rigid body's principal moments obey the triangle inequality.
  if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
    throw ModelError(what + "principal moments " + fmtNumber(moments[0]) + ", " +
                     fmtNumber(moments[1]) + ", " + fmtNumber(moments[2]) +
                     " violate the triangle inequality: no rigid body has this inertia");
  }
  return y;
}

// Adds the inertia y (expressed in `frame` = body_M_frame) to the body's inertia.
void mergeInertia(Inertia& body, const Inertia& y, const SE3& body_M_frame) {
  if (y.mass == 0.0) return;
  CompositeInertia sum = CompositeInertia::fromInertia(body);
  sum += CompositeInertia::fromInertia(y.transformedBy(body_M_frame));
  body.mass = sum.mass;
  body.com = sum.first_moment / sum.mass;
  const Matrix3 c = skew(body.com);
  body.inertia_com = sum.inertia_origin + sum.mass * c * c;
}

struct Builder {
  const std::string& path;
  Model& model;
  std::vector<double> lower, upper, effort, velocity;

  int addBody(int parent, const SE3& placement, const Vector3& axis, const std::string& body_name,
              const std::string& joint_name) {
    const int id = model.nbodies++;
    model.parent.push_back(parent);
    model.subtree_end.push_back(id + 1);
    model.joint_placement.push_back(placement);
    model.axis.push_back(axis);
    model.inertia.emplace_back();
    model.body_names.push_back(body_name);
    model.joint_names.push_back(joint_name);
    model.frames.push_back({body_name, id, SE3()});
    return id;
  }

  // The link's collision spheres, attached to `body` at body_M_link.
  void addCollisionSpheres(const urdf::Link& link, int body, const SE3& body_M_link) {
    for (std::size_t k = 0; k < link.collision_array.size(); ++k) {
      const urdf::Collision& collision = *link.collision_array[k];
      if (!collision.geometry || collision.geometry->type != urdf::Geometry::SPHERE) continue;
      const double radius = static_cast<const urdf::Sphere&>(*collision.geometry).radius;
      const std::string name =
          collision.name.empty() ? link.name + "_" + std::to_string(k) : collision.name;
      const SE3 placement = body_M_link * toSE3(collision.origin);
      if (!(std::isfinite(radius) && radius > 0.0) || !placement.p.allFinite())
        throw ModelError("URDF '" + path + "', link '" + link.name + "', collision '" + name +
                         "': sphere radius " + fmtNumber(radius) +
                         " is not a finite positive length, or its origin is not finite");
      model.collision_spheres.push_back({name, body, placement.p, radius});
    }
  }

  // Visits the link attached to `body` at body_M_link, then its children depth-first.
  void visit(const urdf::Link& link, int body, const SE3& body_M_link) {
    mergeInertia(model.inertia[body], linkInertia(path, link), body_M_link);
    addCollisionSpheres(link, body, body_M_link);
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = findChild(*joint, link);
      const SE3 link_M_joint = toSE3(joint->parent_to_joint_origin_transform);
      const std::string what = "URDF '" + path + "', joint '" + joint->name + "': ";
      if (joint->type == urdf::Joint::FIXED) {
        const SE3 body_M_child = body_M_link * link_M_joint;
        model.frames.push_back({child->name, body, body_M_child});
        visit(*child, body, body_M_child);
      } else if (joint->type == urdf::Joint::REVOLUTE) {
        Vector3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-12)
          throw ModelError(what + "axis (" + fmtNumber(axis.x()) + ", " + fmtNumber(axis.y()) +
                           ", " + fmtNumber(axis.z()) + ") is not a direction");
        axis.normalize();
        if (!joint->limits) throw ModelError(what + "revolute joint without <limit>");
        const urdf::JointLimits& lim = *joint->limits;
        if (!(lim.lower < lim.upper))
          throw ModelError(what + "limit lower=" + fmtNumber(lim.lower) +
                           " is not below upper=" + fmtNumber(lim.upper));
        lower.push_back(lim.lower);
        upper.push_back(lim.upper);
        effort.push_back(lim.effort);
        velocity.push_back(lim.velocity);
        const int id = addBody(body, body_M_link * link_M_joint, axis, child->name, joint->name);
        visit(*child, id, SE3());
      } else {
        throw ModelError(what + "type '" + typeName(joint->type) +
                         "' is not supported (the virtual human takes revolute and fixed joints)");
      }
    }
  }

  static urdf::LinkConstSharedPtr findChild(const urdf::Joint& joint, const urdf::Link& link) {
    for (const auto& c : link.child_links)
      if (c->name == joint.child_link_name) return c;
    throw ModelError("URDF: joint '" + joint.name + "' child link '" + joint.child_link_name +
                     "' not found");
  }

  static std::string typeName(int type) {
    switch (type) {
      case urdf::Joint::CONTINUOUS:
        return "continuous";
      case urdf::Joint::PRISMATIC:
        return "prismatic";
      case urdf::Joint::FLOATING:
        return "floating";
      case urdf::Joint::PLANAR:
        return "planar";
      default:
        return "unknown";
    }
  }
};

// urdfdom says why it rejects a file, or what it drops while keeping the rest, only through
// console_bridge's log, whose handler is one per process. One handler is installed, once: it
// passes an error to the parse under way on the same thread (so that the refusal can carry
// urdfdom's words), and a warning, or an error no parse listens for, to stderr as console_bridge
// would.
class ParserMessages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (listening_ && level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!listening_->empty()) *listening_ += "; ";
      *listening_ += text;
    } else {
      fallback_.log(text, level, "urdfdom", 0);
    }
  }
  // Collects the messages of the calling thread into `messages` until the returned guard ends.
  struct Listening {
    explicit Listening(std::string& messages) { listening_ = &messages; }
    ~Listening() { listening_ = nullptr; }
    Listening(const Listening&) = delete;
    Listening& operator=(const Listening&) = delete;
  };
  static void install() {
    static ParserMessages handler;
    static std::once_flag installed;
    std::call_once(installed, [] { console_bridge::useOutputHandler(&handler); });
  }

 private:
  static thread_local std::string* listening_;
  console_bridge::OutputHandlerSTD fallback_;
};
thread_local std::string* ParserMessages::listening_ = nullptr;

Eigen::VectorXd toVector(const std::vector<double>& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

}  // namespace

Model loadUrdfModel(const std::string& path) {
  const std::string text = readUrdfFile(path);
  checkStructure(path, text);
  ParserMessages::install();
  std::string parser_messages;
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    const ParserMessages::Listening listening(parser_messages);
    urdf_model = urdf::parseURDF(text);
  }
  if (!urdf_model)
    throw ModelError("urdfdom rejected URDF '" + path + "': " +
                     (parser_messages.empty() ? std::string("no reason given") : parser_messages));
  // urdfdom keeps a link whose part it could not read (without that part): not a sound body.
  if (!parser_messages.empty())
    throw ModelError("urdfdom could not read all of URDF '" + path + "': " + parser_messages);
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw ModelError("URDF '" + path + "' has no root link");

  Model model;
  model.source = path;
  Builder builder{path, model, {}, {}, {}, {}};
  builder.addBody(-1, SE3(), Vector3::Zero(), root->name, "root_joint");
  builder.visit(*root, 0, SE3());
  for (int i = model.nbodies - 1; i > 0; --i) {  // depth-first order: children after parents
    int& end = model.subtree_end[model.parent[i]];
    end = std::max(end, model.subtree_end[i]);
  }
  model.nv = Model::kRootNv + model.nbodies - 1;
  model.nq = Model::kRootNq + model.nbodies - 1;
  model.lower_limit = toVector(builder.lower);
  model.upper_limit = toVector(builder.upper);
  model.effort_limit = toVector(builder.effort);
  model.velocity_limit = toVector(builder.velocity);
  for (const Inertia& y : model.inertia) model.total_mass += y.mass;
  if (!(model.total_mass > 0.0)) throw ModelError("URDF '" + path + "' has no mass");
  return model;
}

}  // namespace vh
