// World's MuJoCo engine (Debian's libmujoco-dev 2.2.2): the same robot, ground, terrain,
// joint limits, torques and pushes as the Bullet engine, for cross-checking gaits in a
// second contact model. MuJoCo 2.2 builds models only from XML, so the robot model is
// written as MJCF (from RobotModel, not from the URDF file: the same numbers Bullet gets)
// and loaded from memory; a terrain box added later rebuilds the model and carries the
// state over.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/engine.h"

namespace pronk::sim {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// The two engines get the same inertias: diagonal in the link frame (model/robot_model.h).
std::string inertial(const model::LinkInertia& link) {
  const model::Mat3& I = link.inertia;
  if (std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)) > 1e-9 * I.trace())
    throw std::invalid_argument("link " + link.name + ": inertia must be diagonal in the link frame");
  if (!(link.mass_kg > 0)) throw std::invalid_argument("link " + link.name + ": MuJoCo needs a mass > 0");
  return "<inertial pos=\"" + vec(link.com) + "\" mass=\"" + num(link.mass_kg) + "\" diaginertia=\"" +
         vec(Vec3(I(0, 0), I(1, 1), I(2, 2))) + "\"/>";
}

// Robot geoms collide with the ground and terrain only, as Bullet's robot has no
// self-collision: the model lists those pairs (contact_pairs below) and MuJoCo checks only
// them, with the contact parameters the pairs give; the geoms carry only their shape.
std::string geom(const model::Shape& s, const std::string& name) {
  std::string type, size;
  switch (s.kind) {
    case model::Shape::Kind::Box:
      type = "box";
      size = vec(s.size / 2);
      break;
    case model::Shape::Kind::Sphere:
      type = "sphere";
      size = num(s.size.x());
      break;
    case model::Shape::Kind::Cylinder:
      type = "cylinder";
      size = num(s.size.x()) + " " + num(s.size.z() / 2);
      break;
  }
  return "<geom name=\"" + name + "\" type=\"" + type + "\" size=\"" + size + "\" pos=\"" +
         vec(s.origin.translation()) + "\" quat=\"" + quat(s.origin.linear()) + "\"/>";
}

std::string world_geom(const std::string& name, const std::string& type, const std::string& size, const Vec3& pos,
                       double yaw) {
  return "<geom name=\"" + name + "\" type=\"" + type + "\" size=\"" + size + "\" pos=\"" + vec(pos) +
         "\" euler=\"0 0 " + num(yaw) + "\"/>";
}

// Every robot geom against every world geom. A contact's friction is the world geom's
// (the ground's or the plank's), as in Bullet, where the robot's 1 multiplies it: the
// sliding friction in both tangent directions, no torsional or rolling friction, default
// softness (what MuJoCo's geom mixing gave when the geoms carried them). Listing the pairs
// (collision="predefined") skips MuJoCo's broad phase, whose sweep axis (an eigen
// decomposition of the geoms' spread, every step) took a tenth of a closed-loop roll-out
// for ten geoms (the walking trot ran 76x real time with it, 86x without).
// On flat ground the roll-outs are the same to the last bit; with a terrain box MuJoCo
// may order the contacts differently, which moves results in the last digits.
std::string contact_pairs(int robot_geoms, const std::vector<double>& world_friction) {
  std::string out = "<contact>\n";
  for (int r = 0; r < robot_geoms; ++r)
    for (std::size_t w = 0; w < world_friction.size(); ++w) {
      const std::string f = num(world_friction[w]);
      out += "<pair geom1=\"r" + std::to_string(r) + "\" geom2=\"w" + std::to_string(w) + "\" condim=\"3\" friction=\"" +
             f + " " + f + " 0 0 0\"/>\n";
    }
  return out + "</contact>\n";
}

// MuJoCo sizes its buffers by the most contacts (nconmax) and constraint rows (njmax)
// a step may have, its stack with the square of the rows, and zeroes them at every
// reset: at a fixed 500 rows that took 2 % of a 20 s roll-out. No listed pair makes more
// than 8 contacts (box on box; a sphere makes 1, a box on the plane 4), and a robot geom
// touches at most two world geoms at once (the ground and a box, or two boxes); an
// elliptic contact is 3 rows, a joint limit 1. A step that still runs out throws
// (MujocoEngine::step), it does not drop contacts.
std::string buffer_sizes(int robot_geoms, std::size_t world_geoms) {
  const int contacts = 8 * robot_geoms * static_cast<int>(std::min<std::size_t>(world_geoms, 2));
  return "<size nconmax=\"" + std::to_string(contacts) + "\" njmax=\"" + std::to_string(3 * contacts + kNumJoints) + "\"/>\n";
}

std::string mjcf(const model::RobotModel& m, const WorldSettings& s, const std::vector<TerrainBox>& terrain) {
  std::ostringstream x;
  x << "<mujoco model=\"pronk\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
    // Elliptic friction cones with a high impedance ratio: MuJoCo's soft contacts let a
    // loaded foot creep at the default (impratio 1), where Bullet's (and the ground's)
    // static friction holds it; MuJoCo Menagerie's legged robots use the same.
    << "<option timestep=\"" << num(s.time_step_s) << "\" gravity=\"" << vec(s.gravity)
    << "\" cone=\"elliptic\" impratio=\"100\" collision=\"predefined\">\n"
    // The model has no springs, dampers or fluid: the passive forces are zeros, and
    // computing them took 0.5 % of a closed-loop roll-out.
    << "<flag passive=\"disable\"/>\n</option>\n"
    << "<worldbody>\n"
    << world_geom("w0", "plane", "0 0 1", Vec3(0, 0, s.ground_height_m), 0.0) << "\n";
  std::vector<double> world_friction{s.ground_friction};
  for (const auto& b : terrain) {
    x << world_geom("w" + std::to_string(world_friction.size()), "box", vec(b.half_extents), b.center, b.yaw_rad) << "\n";
    world_friction.push_back(b.friction);
  }

  int robot_geoms = 0;

  auto collisions = [&](int leg, int segment) {
    std::string out;
    for (const auto& g : m.geometry())
      if (g.leg == leg && g.segment == segment)
        for (const auto& c : g.collisions) out += geom(c, "r" + std::to_string(robot_geoms++)) + "\n";
    return out;
  };
  x << "<body name=\"base\">\n<freejoint name=\"root\"/>\n" << inertial(m.base()) << "\n" << collisions(-1, -1);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& L = m.leg(leg);
    for (int k = 0; k < model::kJointsPerLeg; ++k) {
      const auto& j = L.joints[k];
      x << "<body name=\"link" << 3 * leg + k << "\" pos=\"" << vec(j.origin) << "\">\n"
        << "<joint name=\"j" << 3 * leg + k << "\" type=\"hinge\" axis=\"" << vec(j.axis)
        << "\" limited=\"true\" range=\"" << num(j.lower_rad) << " " << num(j.upper_rad)
        // A mechanical stop: as stiff as the step allows (time constant 2 steps), where
        // MuJoCo's default (20 ms) lets 30 Nm push a shank 0.5 rad past it.
        << "\" solreflimit=\"" << num(2 * s.time_step_s) << " 1\" solimplimit=\"0.95 0.99 0.001\"/>\n"
        << inertial(L.links[k]) << "\n"
        << collisions(leg, k);
    }
    x << "</body>\n</body>\n</body>\n";
  }
  x << "</body>\n</worldbody>\n" << contact_pairs(robot_geoms, world_friction) << buffer_sizes(robot_geoms, world_friction.size())
    << "</mujoco>\n";
  return x.str();
}

// MuJoCo 2.2's XML parser keeps global state: one model is parsed at a time.
std::mutex& parser_mutex() {
  static std::mutex m;
  return m;
}

mjModel* load_model(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();   // 2 MB of file table: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "pronk_robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the model file in memory");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard lock(parser_mutex());
    model = mj_loadXML(name, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo could not load pronk's robot model: ") + error);
  return model;
}

class MujocoEngine final : public Engine {
 public:
  MujocoEngine(const model::RobotModel& m, const WorldSettings& s) : model_(m), settings_(s) { build(); }
  ~MujocoEngine() override { release(); }

  void reset(const Eigen::Isometry3d& base_pose, const JointVector& q, const JointVector& dq, const Vec3& v,
             const Vec3& w) override {
    mj_resetData(m_, d_);
    const Vec3 p = base_pose.translation();
    const Eigen::Quaterniond r(base_pose.linear());
    for (int k = 0; k < 3; ++k) d_->qpos[k] = p[k];
    d_->qpos[3] = r.w();
    d_->qpos[4] = r.x();
    d_->qpos[5] = r.y();
    d_->qpos[6] = r.z();
    // A free joint's velocity: its origin's linear velocity in the world frame, its
    // angular velocity in the body frame.
    const Vec3 w_body = base_pose.linear().transpose() * w;
    for (int k = 0; k < 3; ++k) {
      d_->qvel[k] = v[k];
      d_->qvel[3 + k] = w_body[k];
    }
    for (int j = 0; j < kNumJoints; ++j) {
      d_->qpos[qpos_[j]] = q[j];
      d_->qvel[dof_[j]] = dq[j];
    }
    diverged_ = false;
    mj_forward(m_, d_);
    kinematics_stale_ = false;
  }

  void step(const JointVector& tau, const Vec3& push) override {
    mju_zero(d_->qfrc_applied, m_->nv);
    for (int j = 0; j < kNumJoints; ++j) d_->qfrc_applied[dof_[j]] = tau[j];
    mju_zero(d_->xfrc_applied, 6 * m_->nbody);
    // xfrc_applied acts at the body's CoM, as Bullet's addBaseForce does.
    for (int k = 0; k < 3; ++k) d_->xfrc_applied[6 * base_ + k] = push[k];
    // mj_step, written out: its checks of qpos, qvel and qacc call a library function per
    // number, 1 % of a closed-loop roll-out; these do the same inline. MuJoCo answers a
    // bad value by resetting the simulation; for pronk that is a diverged roll-out, not a
    // robot back at its start.
    if (any_bad(d_->qpos, m_->nq) || any_bad(d_->qvel, m_->nv)) diverge();
    mj_forward(m_, d_);
    if (any_bad(d_->qacc, m_->nv)) {
      diverge();
      mj_forward(m_, d_);
    }
    if (d_->warning[mjWARN_CONTACTFULL].number > 0 || d_->warning[mjWARN_CNSTRFULL].number > 0)
      throw std::logic_error("MuJoCo ran out of contact buffer (buffer_sizes is too small for this terrain)");
    mj_Euler(m_, d_);
    // The contacts read below are those of the step just taken. The link frames (xpos,
    // xmat) still describe the state before it; only link_frame() needs them, so they
    // are brought up to date there, not here: that costs 11 % of a closed-loop roll-out.
    kinematics_stale_ = true;
  }

  void read(RobotState& s) const override {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Vec3(d_->qpos[0], d_->qpos[1], d_->qpos[2]);
    const Eigen::Quaterniond r = Eigen::Quaterniond(d_->qpos[3], d_->qpos[4], d_->qpos[5], d_->qpos[6]).normalized();
    base.linear() = r.toRotationMatrix();
    if (diverged_) base.translation().setConstant(std::numeric_limits<double>::quiet_NaN());
    s.base_pose = base;
    s.base_orientation = r;
    s.base_linear_velocity = Vec3(d_->qvel[0], d_->qvel[1], d_->qvel[2]);
    s.base_angular_velocity = base.linear() * Vec3(d_->qvel[3], d_->qvel[4], d_->qvel[5]);
    for (int j = 0; j < kNumJoints; ++j) {
      s.q[j] = d_->qpos[qpos_[j]];
      s.dq[j] = d_->qvel[dof_[j]];
    }
    clear_contacts(s);
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
      const bool robot1 = b1 != 0, robot2 = b2 != 0;
      if (robot1 == robot2) continue;
      mjtNum f[6];
      mj_contactForce(m_, d_, i, f);
      // f is in the contact frame (rows of c.frame: normal from geom1 to geom2, two
      // tangents), the force geom1 exerts on geom2.
      Vec3 force = Vec3::Zero();
      for (int k = 0; k < 3; ++k) force += f[k] * Vec3(c.frame[3 * k], c.frame[3 * k + 1], c.frame[3 * k + 2]);
      if (robot1) force = -force;
      record_contact(s, (robot1 ? b1 : b2) - base_ - 1, force);
    }
  }

  void add_terrain_box(const TerrainBox& box) override {
    // Static geoms belong to the model: rebuild it and carry the state over.
    std::vector<double> qpos(d_->qpos, d_->qpos + m_->nq), qvel(d_->qvel, d_->qvel + m_->nv);
    const double time = d_->time;
    terrain_.push_back(box);
    release();
    build();
    std::copy(qpos.begin(), qpos.end(), d_->qpos);
    std::copy(qvel.begin(), qvel.end(), d_->qvel);
    d_->time = time;
    mj_forward(m_, d_);
    kinematics_stale_ = false;
  }

  Eigen::Isometry3d link_frame(int link) const override {
    if (kinematics_stale_) {
      mj_kinematics(m_, d_);
      kinematics_stale_ = false;
    }
    const int b = base_ + 1 + link;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Vec3(d_->xpos[3 * b], d_->xpos[3 * b + 1], d_->xpos[3 * b + 2]);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) R(i, k) = d_->xmat[9 * b + 3 * i + k];
    t.linear() = R;
    return t;
  }

 private:
  void build() {
    const std::string xml = mjcf(model_, settings_, terrain_);
    // For looking at what MuJoCo gets: PRONK_MUJOCO_XML=F writes the model there.
    if (const char* dump = std::getenv("PRONK_MUJOCO_XML")) std::ofstream(dump) << xml;
    m_ = load_model(xml);
    d_ = mj_makeData(m_);
    base_ = mj_name2id(m_, mjOBJ_BODY, "base");
    for (int j = 0; j < kNumJoints; ++j) {
      const int id = mj_name2id(m_, mjOBJ_JOINT, ("j" + std::to_string(j)).c_str());
      qpos_[j] = m_->jnt_qposadr[id];
      dof_[j] = m_->jnt_dofadr[id];
      // Bodies are written base, then each leg's three links in order: body base + 1 + j.
      if (m_->jnt_bodyid[id] != base_ + 1 + j) throw std::logic_error("MuJoCo reordered pronk's bodies");
    }
  }
  // As mju_isBad: NaN or beyond mjMAXVAL.
  static bool any_bad(const mjtNum* x, int n) {
    for (int i = 0; i < n; ++i)
      if (!(std::abs(x[i]) <= mjMAXVAL)) return true;
    return false;
  }
  void diverge() {
    mj_resetData(m_, d_);
    diverged_ = true;
  }
  void release() {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    d_ = nullptr;
    m_ = nullptr;
  }

  const model::RobotModel& model_;
  WorldSettings settings_;
  std::vector<TerrainBox> terrain_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int base_ = 1;
  std::array<int, kNumJoints> qpos_{}, dof_{};
  bool diverged_ = false;
  mutable bool kinematics_stale_ = false;   // xpos/xmat lag qpos after step()
};

}  // namespace

bool mujoco_available() { return true; }

std::string mujoco_model_xml(const model::RobotModel& model, const WorldSettings& settings) {
  return mjcf(model, settings, {});
}

std::unique_ptr<Engine> make_mujoco_engine(const model::RobotModel& model, const WorldSettings& settings) {
  return std::make_unique<MujocoEngine>(model, settings);
}

}  // namespace pronk::sim
