// A bad URDF gives a ModelError that names the file, the element and the value; never a crash.
#include <fstream>
#include <iterator>
#include <string>

#include "model_fixture.hpp"
#include "multibody/model_error.hpp"
#include "plant/plant.hpp"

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

// What urdfdom refuses and our own checks do not look at (a joint's origin): the error carries
// urdfdom's own words, not a pointer to stderr.
TEST(UrdfErrors, UrdfdomRefusalCarriesItsWords) {
  std::string j = joint("j1", "revolute", "a", "b");
  j.replace(j.find("xyz=\"0 0 0.1\""), std::string("xyz=\"0 0 0.1\"").size(), "xyz=\"0 abc 0.1\"");
  const std::string path = writeUrdf("joint_origin", robot(link("a") + link("b") + j));
  const std::string msg = loadError(path);
  EXPECT_NE(msg.find("urdfdom rejected URDF '" + path + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[abc]"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("stderr"), std::string::npos) << msg;
}

// A number urdfdom cannot read inside a link: it would only log it and keep the link with a zero
// mass (an <inertial> <origin>) or without the shape (a <collision> geometry). Refused by name.
TEST(UrdfErrors, UnreadableNumberInALinkNamesTheElementAndItsText) {
  struct Case {
    std::string from, to, expected;
  };
  const Case cases[] = {
      {"<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n  <mass",
       "<origin xyz=\"0 0 0\" rpy=\"0 abc 0\"/>\n  <mass",
       "<origin> rpy='0 abc 0' is not 3 numbers"},
      {"<mass value=\"1\"/>", "<mass value=\"1 kg\"/>", "<mass> value='1 kg' is not a number"},
      {"<mass value=\"1\"/>", "<mass/>", "<mass> has no value attribute"},
      {"</inertial>",
       "</inertial><collision><geometry><sphere radius=\"0.1.2\"/></geometry></collision>",
       "<sphere> radius='0.1.2' is not a number"},
      {"</inertial>", "</inertial><collision><geometry><box size=\"1 1\"/></geometry></collision>",
       "<box> size='1 1' is not 3 numbers"}};
  for (const Case& c : cases) {
    std::string b = link("b");
    b.replace(b.find(c.from), c.from.size(), c.to);
    const std::string path =
        writeUrdf("numbers", robot(link("a") + b + joint("j1", "revolute", "a", "b")));
    const std::string msg = loadError(path);
    EXPECT_NE(msg.find(path + "', line "), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
  }
}

// A leaf link without <inertial> on a revolute joint leaves the joint moving no inertia: refused
// by the plant with the joint named, not simulated into NaN.
TEST(UrdfErrors, JointMovingNoInertiaIsRefusedByName) {
  std::ifstream in(VH_DEFAULT_URDF);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t link = text.find("<link name=\"r_toe\">");
  ASSERT_NE(link, std::string::npos);
  const std::size_t begin = text.find("<inertial>", link);
  const std::size_t end = text.find("</inertial>", begin) + std::string("</inertial>").size();
  text.erase(begin, end - begin);
  const std::string path = writeUrdf("massless_toe", text);
  const Model model = loadUrdfModel(path);
  try {
    Plant plant(model, PlantParameters());
    ADD_FAILURE() << "no error for " << path;
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("joint 'r_toe_flex' moves no inertia"), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(Plant(virtualHuman(), PlantParameters()));
}

}  // namespace
}  // namespace vh::test
