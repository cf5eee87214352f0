// World's Bullet engine: a floating-base btMultiBody built from RobotModel, a ground
// plane, terrain boxes, joint limits and the contact readout.
#include "sim/engine.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pronk::sim {
namespace {

static_assert(sizeof(btScalar) == sizeof(double), "pronk needs Bullet built with double precision");

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 eig(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform bt(const Eigen::Isometry3d& t) {
  Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Vec3(t.translation())));
}

Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}

// Bullet takes diagonal inertias in the link's own axes; the URDF gives them that way.
btVector3 diagonal_inertia(const model::LinkInertia& link) {
  const model::Mat3& I = link.inertia;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off > 1e-9 * I.trace())
    throw std::invalid_argument("link " + link.name + ": inertia must be diagonal in the link frame");
  return btVector3(I(0, 0), I(1, 1), I(2, 2));
}

std::unique_ptr<btCollisionShape> make_shape(const model::Shape& s) {
  switch (s.kind) {
    case model::Shape::Kind::Box:
      return std::make_unique<btBoxShape>(bt(Vec3(s.size / 2)));
    case model::Shape::Kind::Sphere:
      return std::make_unique<btSphereShape>(s.size.x());
    case model::Shape::Kind::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(s.size.x(), s.size.y(), s.size.z() / 2));
  }
  return nullptr;
}

struct BulletEngine final : Engine {
  const model::RobotModel& model;
  WorldSettings settings;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::array<bool, kNumJoints> limit_active{};
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  // Link CoM in its URDF link frame; Bullet's link frames sit at the CoM.
  std::array<Vec3, kNumJoints> link_com{};
  Vec3 base_com = Vec3::Zero();
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;

  btCollisionShape* own(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }

  // A compound of the link's collision shapes, expressed relative to its CoM frame.
  btCollisionShape* collision_shape(const std::vector<model::Shape>& list, const Vec3& com) {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    Eigen::Isometry3d to_com = Eigen::Isometry3d::Identity();
    to_com.translation() = -com;
    for (const auto& s : list) compound->addChildShape(bt(to_com * s.origin), own(make_shape(s)));
    return own(std::move(compound));
  }

  void add_collider(int link, btCollisionShape* shape, double friction) {
    auto c = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
    c->setCollisionShape(shape);
    c->setFriction(friction);
    c->setRestitution(0.0);
    // Bullet's static filter group would let links pass through the ground: use the
    // default group with an all-filter mask.
    world->addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    c->setActivationState(DISABLE_DEACTIVATION);
    if (link < 0)
      body->setBaseCollider(c.get());
    else
      body->getLink(link).m_collider = c.get();
    colliders.push_back(std::move(c));
  }

  void add_static(std::unique_ptr<btCollisionShape> shape, const btTransform& where, double friction,
                  double restitution) {
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(own(std::move(shape)));
    obj->setWorldTransform(where);
    // Bullet multiplies the two bodies' frictions; robot colliders have 1, so the
    // ground's (or terrain's) friction is the contact's friction.
    obj->setFriction(friction);
    obj->setRestitution(restitution);
    world->addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    statics.push_back(std::move(obj));
  }

  // A joint-limit constraint costs solver rows every step; it only takes part while its
  // joint is within reach of a limit during the coming step (plus a margin).
  void update_limits(const model::RobotModel& model, double dt) {
    for (int j = 0; j < kNumJoints; ++j) {
      const double q = body->getJointPos(j), reach = std::abs(body->getJointVel(j)) * dt + 0.05;
      const bool near = q < model.joint(j).lower_rad + reach || q > model.joint(j).upper_rad - reach;
      if (near == limit_active[j]) continue;
      if (near)
        world->addMultiBodyConstraint(limits[j].get());
      else
        world->removeMultiBodyConstraint(limits[j].get());
      limit_active[j] = near;
    }
  }

  void update_kinematics() {
    body->forwardKinematics(scratch_q, scratch_v);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  }
  BulletEngine(const model::RobotModel& m, const WorldSettings& st);
  ~BulletEngine() override;
  void reset(const Eigen::Isometry3d& base_pose, const JointVector& q, const JointVector& dq, const Vec3& v,
             const Vec3& w) override;
  void step(const JointVector& tau, const Vec3& push) override;
  void read(RobotState& s) const override;
  void add_terrain_box(const TerrainBox& box) override;
  Eigen::Isometry3d link_frame(int link) const override;
};

BulletEngine::BulletEngine(const model::RobotModel& m, const WorldSettings& st) : model(m), settings(st) {
  BulletEngine& I = *this;
  I.world = std::make_unique<btMultiBodyDynamicsWorld>(&I.dispatcher, &I.broadphase, &I.solver,
                                                       &I.collision_config);
  I.world->setGravity(bt(settings.gravity));
  I.world->getSolverInfo().m_numIterations = settings.solver_iterations;
  // Without split impulse, Bullet corrects joint-limit violations of multibodies;
  // with it a knee driven past its limit stays there.
  I.world->getSolverInfo().m_splitImpulse = false;
  I.world->getSolverInfo().m_leastSquaresResidualThreshold = 1e-10;

  const auto& base = model.base();
  I.base_com = base.com;
  I.body = std::make_unique<btMultiBody>(kNumJoints, base.mass_kg, diagonal_inertia(base),
                                         /*fixedBase=*/false, /*canSleep=*/false);
  // Bullet damps multibody motion by default; the real robot has no such drag.
  I.body->setLinearDamping(0.0);
  I.body->setAngularDamping(0.0);
  I.body->setHasSelfCollision(false);
  I.body->setUseGyroTerm(true);

  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& L = model.leg(leg);
    for (int k = 0; k < model::kJointsPerLeg; ++k) {
      const int link = 3 * leg + k;
      const int parent = k == 0 ? -1 : link - 1;
      const Vec3 parent_com = k == 0 ? base.com : L.links[k - 1].com;
      const auto& joint = L.joints[k];
      const auto& inertia = L.links[k];
      I.link_com[link] = inertia.com;
      I.body->setupRevolute(link, inertia.mass_kg, diagonal_inertia(inertia), parent,
                            btQuaternion::getIdentity(), bt(joint.axis), bt(Vec3(joint.origin - parent_com)),
                            bt(inertia.com), /*disableParentCollision=*/true);
    }
  }
  I.body->finalizeMultiDof();
  I.world->addMultiBody(I.body.get());

  for (const auto& g : model.geometry()) {
    if (g.collisions.empty()) continue;
    if (g.leg < 0) {
      I.add_collider(-1, I.collision_shape(g.collisions, I.base_com), 1.0);
    } else {
      const int link = 3 * g.leg + g.segment;
      I.add_collider(link, I.collision_shape(g.collisions, I.link_com[link]), 1.0);
    }
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& info = model.joint(j);
    I.limits.push_back(
        std::make_unique<btMultiBodyJointLimitConstraint>(I.body.get(), j, info.lower_rad, info.upper_rad));
  }
  I.add_static(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), settings.ground_height_m), btTransform::getIdentity(),
               settings.ground_friction, settings.ground_restitution);
}

BulletEngine::~BulletEngine() {
  BulletEngine& I = *this;
  for (int j = 0; j < kNumJoints; ++j)
    if (I.limit_active[j]) I.world->removeMultiBodyConstraint(I.limits[j].get());
  for (auto& c : I.colliders) I.world->removeCollisionObject(c.get());
  for (auto& s : I.statics) I.world->removeCollisionObject(s.get());
  I.world->removeMultiBody(I.body.get());
}

void BulletEngine::reset(const Eigen::Isometry3d& base_pose, const JointVector& q, const JointVector& dq,
                         const Vec3& v, const Vec3& w) {
  BulletEngine& I = *this;
  Eigen::Isometry3d com_pose = base_pose;
  com_pose.translation() = base_pose * I.base_com;
  I.body->setBaseWorldTransform(bt(com_pose));
  // Bullet's base velocity is that of the base CoM.
  I.body->setBaseVel(bt(Vec3(v + w.cross(base_pose.linear() * I.base_com))));
  I.body->setBaseOmega(bt(w));
  for (int j = 0; j < kNumJoints; ++j) {
    I.body->setJointPos(j, q[j]);
    I.body->setJointVel(j, dq[j]);
  }
  I.body->clearForcesAndTorques();
  // Contacts remembered from the previous placement would act on the new one.
  for (auto& c : I.colliders) I.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      c->getBroadphaseHandle(), &I.dispatcher);
  I.update_kinematics();
}

void BulletEngine::step(const JointVector& tau, const Vec3& push) {
  BulletEngine& I = *this;
  I.update_limits(model, settings.time_step_s);
  I.body->clearForcesAndTorques();
  for (int j = 0; j < kNumJoints; ++j) I.body->addJointTorque(j, tau[j]);
  I.body->addBaseForce(bt(push));
  // maxSubSteps = 0: exactly one step of time_step_s, no interpolation.
  I.world->stepSimulation(settings.time_step_s, 0, settings.time_step_s);
}

void BulletEngine::read(RobotState& s) const {
  const BulletEngine& I = *this;
  const btTransform com_pose = I.body->getBaseWorldTransform();
  Eigen::Isometry3d base = eig(com_pose);
  base.translation() -= base.linear() * I.base_com;
  s.base_pose = base;
  s.base_orientation = Eigen::Quaterniond(base.linear());
  s.base_angular_velocity = eig(I.body->getBaseOmega());
  s.base_linear_velocity = eig(I.body->getBaseVel()) - s.base_angular_velocity.cross(base.linear() * I.base_com);
  for (int j = 0; j < kNumJoints; ++j) {
    s.q[j] = I.body->getJointPos(j);
    s.dq[j] = I.body->getJointVel(j);
  }
  clear_contacts(s);

  // Contact forces: the solver's impulses on each manifold point, divided by the step.
  const int n = I.dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    const btPersistentManifold* manifold = I.dispatcher.getManifoldByIndexInternal(m);
    const auto* c0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const auto* c1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    if ((c0 != nullptr) == (c1 != nullptr)) continue;  // robot-robot or static-static
    const auto* robot = c0 ? c0 : c1;
    const double sign = c0 ? 1.0 : -1.0;  // normals point from body 1 to body 0
    Vec3 force = Vec3::Zero();
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > 1e-3 && pt.m_appliedImpulse <= 0) continue;
      touching = true;
      force += sign * (eig(pt.m_normalWorldOnB) * pt.m_appliedImpulse +
                       eig(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                       eig(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2) /
               settings.time_step_s;
    }
    if (touching) record_contact(s, robot->m_link, force);
  }
}

void BulletEngine::add_terrain_box(const TerrainBox& box) {
  btTransform where(btQuaternion(btVector3(0, 0, 1), box.yaw_rad), bt(box.center));
  add_static(std::make_unique<btBoxShape>(bt(box.half_extents)), where, box.friction, 0.0);
}

Eigen::Isometry3d BulletEngine::link_frame(int link) const {
  Eigen::Isometry3d com_frame = eig(body->getLink(link).m_cachedWorldTransform);
  com_frame.translation() -= com_frame.linear() * link_com[link];
  return com_frame;
}

}  // namespace

std::unique_ptr<Engine> make_bullet_engine(const model::RobotModel& model, const WorldSettings& settings) {
  return std::make_unique<BulletEngine>(model, settings);
}

}  // namespace pronk::sim
