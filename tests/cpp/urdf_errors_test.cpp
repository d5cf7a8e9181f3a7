// A bad URDF gives a ModelError that names the file, the element and the value; never a crash.
#include <fstream>

#include "model_fixture.hpp"
#include "multibody/model_error.hpp"

namespace vh::test {
namespace {

std::string writeUrdf(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + "/" + name + ".urdf";
  std::ofstream(path) << body;
  return path;
}

const char* kLink = R"(<link name="%s"><inertial><origin xyz="0 0 0" rpy="0 0 0"/>
  <mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";

std::string link(const std::string& name) {
  std::string s = kLink;
  return s.replace(s.find("%s"), 2, name);
}

std::string robot(const std::string& inner) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + inner + "\n</robot>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& axis = "0 0 1") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><axis xyz=\"" +
         axis + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>";
}

// Loads and returns the error message; fails the test if no ModelError is thrown.
std::string loadError(const std::string& path) {
  try {
    loadUrdfModel(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

TEST(UrdfErrors, MissingFile) {
  const std::string msg = loadError("/nonexistent/dir/body.urdf");
  EXPECT_NE(msg.find("/nonexistent/dir/body.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(UrdfErrors, MalformedXmlNamesLine) {
  const std::string path =
      writeUrdf("malformed", "<robot name=\"r\">\n<link name=\"a\">\n</robot>");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("not well-formed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line"), std::string::npos) << msg;
}

TEST(UrdfErrors, UnsupportedJointType) {
  for (const char* type : {"continuous", "prismatic", "floating"}) {
    const std::string path = writeUrdf(std::string("type_") + type,
                                       robot(link("a") + link("b") + joint("j1", type, "a", "b")));
    const std::string msg = loadError(path);
    EXPECT_NE(msg.find("joint 'j1'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(type), std::string::npos) << msg;
  }
}

TEST(UrdfErrors, MissingLinkReference) {
  const std::string path =
      writeUrdf("dangling", robot(link("a") + joint("j1", "revolute", "a", "ghost")));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("'j1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'ghost'"), std::string::npos) << msg;
}

TEST(UrdfErrors, NonPositiveDefiniteInertia) {
  std::string bad = link("b");
  bad.replace(bad.find("izz=\"0.1\""), 9, "izz=\"-0.1\"");
  const std::string path =
      writeUrdf("nonpd", robot(link("a") + bad + joint("j1", "revolute", "a", "b")));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("link 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not positive definite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("izz=-0.1"), std::string::npos) << msg;
}

TEST(UrdfErrors, InertiaViolatingTriangleInequality) {
  std::string bad = link("b");
  bad.replace(bad.find("izz=\"0.1\""), 9, "izz=\"0.5\"");
  const std::string path =
      writeUrdf("triangle", robot(link("a") + bad + joint("j1", "revolute", "a", "b")));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("link 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("triangle"), std::string::npos) << msg;
}

TEST(UrdfErrors, NegativeMass) {
  std::string bad = link("b");
  bad.replace(bad.find("value=\"1\""), 9, "value=\"-2\"");
  const std::string path =
      writeUrdf("negmass", robot(link("a") + bad + joint("j1", "revolute", "a", "b")));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("link 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-2"), std::string::npos) << msg;
}

TEST(UrdfErrors, ZeroAxis) {
  const std::string path = writeUrdf(
      "zeroaxis", robot(link("a") + link("b") + joint("j1", "revolute", "a", "b", "0 0 0")));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("'j1'"), std::string::npos) << msg;
}

TEST(UrdfErrors, NotARobot) {
  const std::string path = writeUrdf("notrobot", "<?xml version=\"1.0\"?><world name=\"w\"/>");
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("<robot>"), std::string::npos) << msg;
}

TEST(UrdfErrors, SmallValidTreeLoads) {
  const std::string path =
      writeUrdf("valid", robot(link("a") + link("b") + joint("j1", "revolute", "a", "b")));
  const Model model = loadUrdfModel(path);
  EXPECT_EQ(model.nv, 7);
  EXPECT_EQ(model.nq, 8);
  EXPECT_DOUBLE_EQ(model.total_mass, 2.0);
}

}  // namespace
}  // namespace vh::test
