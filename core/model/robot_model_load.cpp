// Reading a RobotModel from a URDF with urdfdom, and checking that it is the kind of
// robot the rest of pronk assumes: a floating base with four HAA-HFE-KFE legs.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/one_line.h"
#include "io/read_file.h"
#include "model/robot_model.h"

namespace pronk::model {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool has_rotation(const urdf::Pose& p) {
  return std::abs(p.rotation.x) > 1e-12 || std::abs(p.rotation.y) > 1e-12 ||
         std::abs(p.rotation.z) > 1e-12;
}

struct Loader {
  std::string file;

  [[noreturn]] void fail(const std::string& what) const {
    // `what` may quote the file's names and urdfdom's words about its bytes: one line.
    throw ModelError(io::one_line(file + ": " + what));
  }

  LinkInertia inertia_of(const urdf::Link& link) const {
    LinkInertia out;
    out.name = link.name;
    if (!link.inertial) return out;
    const auto& in = *link.inertial;
    if (!(in.mass >= 0) || !std::isfinite(in.mass)) fail("link " + link.name + ": mass must be >= 0");
    Eigen::Isometry3d t = to_isometry(in.origin);
    Mat3 local;
    local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    out.mass_kg = in.mass;
    out.com = t.translation();
    // Express the inertia in link-frame axes so every consumer can ignore the rotation.
    out.inertia = t.linear() * local * t.linear().transpose();
    return out;
  }

  std::vector<Shape> shapes_of(const std::string& link, const std::vector<urdf::VisualSharedPtr>& visuals) const {
    std::vector<Shape> out;
    for (const auto& v : visuals) {
      if (!v || !v->geometry) continue;
      Shape s;
      s.origin = to_isometry(v->origin);
      if (!add_geometry(link, "visual", *v->geometry, s)) continue;
      if (v->material) s.rgba = {v->material->color.r, v->material->color.g, v->material->color.b,
                                 v->material->color.a};
      out.push_back(s);
    }
    return out;
  }

  std::vector<Shape> shapes_of(const std::string& link, const std::vector<urdf::CollisionSharedPtr>& collisions) const {
    std::vector<Shape> out;
    for (const auto& c : collisions) {
      if (!c || !c->geometry) continue;
      Shape s;
      s.origin = to_isometry(c->origin);
      if (add_geometry(link, "collision", *c->geometry, s)) out.push_back(s);
    }
    return out;
  }

  // Meshes are not supported: the model is drawn and simulated from primitives. A size of
  // 0 (or NaN) would reach Bullet as a degenerate shape and the renderer as a NaN matrix.
  bool add_geometry(const std::string& link, const char* kind, const urdf::Geometry& g, Shape& s) const {
    const std::string where = "link " + link + ": a " + kind + " ";
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = Shape::Kind::Box;
        s.size = Vec3(b.dim.x, b.dim.y, b.dim.z);
        if (!s.size.allFinite() || !(s.size.array() > 0).all()) fail(where + "box needs a size of three finite numbers > 0");
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(g);
        s.kind = Shape::Kind::Sphere;
        s.size = Vec3::Constant(sp.radius);
        if (!(sp.radius > 0) || !std::isfinite(sp.radius)) fail(where + "sphere needs a finite radius > 0");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.kind = Shape::Kind::Cylinder;
        s.size = Vec3(c.radius, c.radius, c.length);
        if (!s.size.allFinite() || !(s.size.array() > 0).all())
          fail(where + "cylinder needs a finite radius and length > 0");
        break;
      }
      default:
        return false;
    }
    if (!s.origin.matrix().allFinite()) fail(where + "shape's origin must be finite numbers");
    return true;
  }

  // The single revolute child joint of `link`, named as expected and turning about `axis`.
  const urdf::Joint& revolute_child(const urdf::Link& link, const std::string& name,
                                    const Vec3& axis) const {
    const urdf::Joint* found = nullptr;
    for (const auto& j : link.child_joints) {
      if (j->name == name) found = j.get();
    }
    if (!found) fail("link " + link.name + " has no child joint " + name +
                     " (expected four legs of HAA, HFE and KFE joints)");
    if (found->type != urdf::Joint::REVOLUTE)
      fail("joint " + name + " must be revolute");
    Vec3 a(found->axis.x, found->axis.y, found->axis.z);
    if ((a - axis).norm() > 1e-9)
      fail("joint " + name + " must turn about (" + std::to_string(axis.x()) + ", " +
           std::to_string(axis.y()) + ", " + std::to_string(axis.z()) + ")");
    if (has_rotation(found->parent_to_joint_origin_transform))
      fail("joint " + name + ": rotated joint origins are not supported");
    if (!found->limits) fail("joint " + name + " has no <limit>");
    return *found;
  }

  JointInfo joint_info(const urdf::Joint& j) const {
    JointInfo out;
    out.name = j.name;
    out.axis = Vec3(j.axis.x, j.axis.y, j.axis.z);
    const auto& p = j.parent_to_joint_origin_transform.position;
    out.origin = Vec3(p.x, p.y, p.z);
    out.lower_rad = j.limits->lower;
    out.upper_rad = j.limits->upper;
    out.effort_nm = j.limits->effort;
    out.velocity_radps = j.limits->velocity;
    if (!(out.lower_rad < out.upper_rad))
      fail("joint " + j.name + ": lower limit must be below the upper limit");
    if (!(out.effort_nm > 0) || !(out.velocity_radps > 0))
      fail("joint " + j.name + ": effort and velocity limits must be > 0");
    return out;
  }

  // Segment offsets below HAA must lie on the leg's -z axis: the analytic IK relies on it.
  double length_along_minus_z(const Vec3& offset, const std::string& what) const {
    if (std::abs(offset.x()) > 1e-9 || std::abs(offset.y()) > 1e-9 || offset.z() >= 0)
      fail(what + " must be straight below its parent joint (offset along -z)");
    return -offset.z();
  }

  // HFE may sit below the HAA (StarlETH) or beside it (A1's thigh outboard of the hip
  // motor), but not ahead or behind it: the IK's HAA step solves for y and z only.
  void hfe_offset(const Vec3& offset, const std::string& what, LegInfo& info) const {
    if (std::abs(offset.x()) > 1e-9 || offset.z() > 1e-9)
      fail(what + " must be below or beside the HAA joint (an offset in y and -z, none in x)");
    if (std::abs(offset.y()) < 1e-9 && offset.z() > -1e-9)
      fail(what + " must not coincide with the HAA joint");
    info.segment_lengths_m[0] = 0.0 - offset.z();   // 0.0 - 0.0: +0, not -0
    info.lateral_offset_m = offset.y();
  }
};

}  // namespace

JointNaming JointNaming::pronk_default() {
  JointNaming n;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < kJointsPerLeg; ++k)
      n.joints[leg * kJointsPerLeg + k] = std::string(kLegNames[leg]) + "_" + kJointKinds[k];
  return n;
}

RobotModel RobotModel::load(const std::filesystem::path& urdf, const JointNaming& naming) {
  // StarlETH's URDF is 12 KB; the cap turns a wrong path (/dev/zero) into one line.
  std::string text;
  try {
    text = io::read_file(urdf, std::size_t{64} << 20, "URDF robot model");
  } catch (const io::IoError& e) {
    throw ModelError(e.what());
  }
  return parse(text, urdf.string(), naming);
}

RobotModel RobotModel::parse(std::string_view xml, const std::string& source, const JointNaming& naming) {
  Loader L{source};
  // urdfdom reports parse errors through console_bridge; pronk reports them itself.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  // TinyXML 2.6.2 (under urdfdom) can step over a text's terminating NUL: after a
  // truncated multi-byte UTF-8 sequence at the very end it reads past the buffer (found
  // by fuzz_urdf). NUL padding ends the text for it at the same place and keeps those
  // steps inside the buffer.
  std::string padded(xml);
  padded.append(8, '\0');
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(padded);
  if (!parsed) L.fail("not a valid URDF robot description (XML or URDF structure is malformed)");
  const urdf::Link* root = parsed->getRoot().get();
  if (!root) L.fail("the URDF has no root link");

  RobotModel m;
  m.name_ = parsed->getName();
  m.base_ = L.inertia_of(*root);
  if (!(m.base_.mass_kg > 0)) L.fail("the base link " + root->name + " needs a mass > 0");
  if (root->child_joints.size() != kNumLegs)
    L.fail("the base must have exactly four legs (found " +
           std::to_string(root->child_joints.size()) + " joints on " + root->name + ")");
  m.geometry_.push_back({root->name, -1, -1, L.shapes_of(root->name, root->visual_array),
                         L.shapes_of(root->name, root->collision_array)});

  const std::array<Vec3, kJointsPerLeg> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitY()};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegInfo& info = m.legs_[leg];
    info.name = kLegNames[leg];
    const urdf::Link* link = root;
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const urdf::Joint& j = L.revolute_child(*link, naming.joints[leg * kJointsPerLeg + k], axes[k]);
      info.joints[k] = L.joint_info(j);
      link = parsed->getLink(j.child_link_name).get();
      if (!link) L.fail("joint " + j.name + " names a missing child link");
      info.links[k] = L.inertia_of(*link);
      m.geometry_.push_back({link->name, leg, k, L.shapes_of(link->name, link->visual_array),
                             L.shapes_of(link->name, link->collision_array)});
    }
    info.hip = info.joints[0].origin;
    L.hfe_offset(info.joints[1].origin, info.joints[1].name, info);
    info.segment_lengths_m[1] = L.length_along_minus_z(info.joints[2].origin, info.joints[2].name);

    // The foot: a fixed child of the shank carrying a sphere collision.
    const urdf::Link* shank = link;
    const urdf::Joint* foot_joint = nullptr;
    for (const auto& j : shank->child_joints)
      if (j->type == urdf::Joint::FIXED) foot_joint = j.get();
    if (!foot_joint) L.fail("link " + shank->name + " needs a fixed child joint to the foot");
    const urdf::Link* foot = parsed->getLink(foot_joint->child_link_name).get();
    if (!foot) L.fail("joint " + foot_joint->name + " names a missing foot link");
    const auto& fp = foot_joint->parent_to_joint_origin_transform.position;
    info.foot_in_shank = Vec3(fp.x, fp.y, fp.z);
    info.segment_lengths_m[2] = L.length_along_minus_z(info.foot_in_shank, "the foot of " + info.name);
    for (const auto& c : foot->collision_array)
      if (c && c->geometry && c->geometry->type == urdf::Geometry::SPHERE)
        info.foot_radius_m = static_cast<const urdf::Sphere&>(*c->geometry).radius;
    if (!(info.foot_radius_m > 0) || !std::isfinite(info.foot_radius_m))
      L.fail("foot link " + foot->name + " needs a sphere collision of finite radius > 0");
    if (foot->inertial && foot->inertial->mass > 0)
      L.fail("foot link " + foot->name + " must be massless (put its mass in the shank)");
    // Foot shapes are drawn and collided with the shank, which carries them.
    LinkGeometry& shank_geometry = m.geometry_.back();
    Eigen::Isometry3d to_shank = Eigen::Isometry3d::Identity();
    to_shank.translation() = info.foot_in_shank;
    for (Shape s : L.shapes_of(foot->name, foot->visual_array)) {
      s.origin = to_shank * s.origin;
      shank_geometry.visuals.push_back(s);
    }
    for (Shape s : L.shapes_of(foot->name, foot->collision_array)) {
      s.origin = to_shank * s.origin;
      shank_geometry.collisions.push_back(s);
    }
    const double lo = info.joints[2].lower_rad, hi = info.joints[2].upper_rad;
    info.knee_sign = (lo + hi) > 0 ? +1 : -1;
  }
  return m;
}

std::filesystem::path RobotModel::default_urdf_path() {
  if (const char* dir = std::getenv("PRONK_DATA_DIR"))
    return std::filesystem::path(dir) / "assets/starleth/starleth.urdf";
  return std::filesystem::path(PRONK_SOURCE_DIR) / "assets/starleth/starleth.urdf";
}

RobotModel RobotModel::load_default() { return load_robot(default_urdf_path().parent_path()); }

}  // namespace pronk::model
