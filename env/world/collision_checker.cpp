#include "env/world/collision_checker.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fcl/fcl.h>

namespace peacock::env {

struct CollisionChecker::Impl {
  // Shape index of each FCL object, pointed to by the object's user data.
  std::vector<std::size_t> indices;
  std::vector<std::string> models;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> solids;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> halfspaces;
  // Planes in world frame (n . x <= d is solid), for the analytic distance.
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  std::vector<std::size_t> plane_indices;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  // The query sphere, preallocated; its radius and pose change per call.
  std::shared_ptr<fcl::Sphered> sphere = std::make_shared<fcl::Sphered>(1.0);
  fcl::CollisionObjectd query{sphere};

  void place(const Eigen::Vector3d& centre, double radius) {
    if (!(radius > 0.0)) throw std::invalid_argument("CollisionChecker: radius must be > 0");
    if (sphere->radius != radius) {
      sphere->radius = radius;
      sphere->computeLocalAABB();
    }
    query.setTransform(fcl::Transform3d(Eigen::Translation3d(centre)));
    query.computeAABB();
  }
};

namespace {

std::size_t indexOf(const fcl::CollisionObjectd* object) {
  return *static_cast<const std::size_t*>(object->getUserData());
}

// Broadphase callback state: the lowest colliding shape index seen so far.
struct FirstHit {
  const fcl::CollisionObjectd* query = nullptr;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  fcl::CollisionRequestd request;  // one contact, no penetration depth: a yes/no answer
};

bool collectLowestHit(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* hit = static_cast<FirstHit*>(data);
  const fcl::CollisionObjectd* other = o1 == hit->query ? o2 : o1;
  const std::size_t index = indexOf(other);
  if (index >= hit->best) return false;  // cannot improve the answer
  fcl::CollisionResultd result;
  if (fcl::collide(o1, o2, hit->request, result) > 0) hit->best = index;
  return false;  // keep going: a lower index may still come
}

}  // namespace

CollisionChecker::CollisionChecker(const World& world) : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  const std::size_t n = world.shapes.size();
  impl.indices.resize(n);  // fixed size from here on: the user-data pointers stay valid
  impl.models.reserve(n);
  std::vector<fcl::CollisionObjectd*> registered;
  for (std::size_t i = 0; i < n; ++i) {
    const Shape& shape = world.shapes[i];
    impl.indices[i] = i;
    impl.models.push_back(shape.model);
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    switch (shape.type) {
      case ShapeType::box:
        geometry = std::make_shared<fcl::Boxd>(shape.box_size);
        break;
      case ShapeType::cylinder:  // FCL's cylinder is centred, along local z, as SDF's
        geometry = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
        break;
      case ShapeType::sphere:
        geometry = std::make_shared<fcl::Sphered>(shape.radius);
        break;
      case ShapeType::mesh: {  // the surface: a sphere inside a closed mesh touches nothing
        if (!shape.mesh) throw std::invalid_argument("CollisionChecker: mesh shape without mesh");
        auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(shape.mesh->triangles.size());
        for (const Eigen::Vector3i& t : shape.mesh->triangles)
          triangles.emplace_back(static_cast<std::size_t>(t.x()), static_cast<std::size_t>(t.y()),
                                 static_cast<std::size_t>(t.z()));
        model->beginModel(static_cast<int>(triangles.size()),
                          static_cast<int>(shape.mesh->vertices.size()));
        model->addSubModel(shape.mesh->vertices, triangles);
        model->endModel();
        model->computeLocalAABB();
        geometry = model;
        break;
      }
      case ShapeType::plane: {
        const Eigen::Vector3d normal = (shape.pose.linear() * shape.plane_normal).normalized();
        const double offset = normal.dot(shape.pose.translation());
        impl.planes.emplace_back(normal, offset);
        impl.plane_indices.push_back(i);
        auto object = std::make_unique<fcl::CollisionObjectd>(
            std::make_shared<fcl::Halfspaced>(normal, offset));
        object->setUserData(&impl.indices[i]);
        impl.halfspaces.push_back(std::move(object));
        continue;
      }
    }
    auto object = std::make_unique<fcl::CollisionObjectd>(geometry, shape.pose);
    object->computeAABB();
    object->setUserData(&impl.indices[i]);
    registered.push_back(object.get());
    impl.solids.push_back(std::move(object));
  }
  impl.manager.registerObjects(registered);
  impl.manager.setup();
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

std::size_t CollisionChecker::shapeCount() const { return impl_->indices.size(); }

std::optional<Collision> CollisionChecker::sphereCollides(const Eigen::Vector3d& centre,
                                                          double radius) const {
  Impl& impl = *impl_;
  impl.place(centre, radius);
  FirstHit hit;
  hit.query = &impl.query;
  // Planes first (few, unbounded); then the tree only has to beat their index.
  for (std::size_t k = 0; k < impl.halfspaces.size(); ++k) {
    const std::size_t index = impl.plane_indices[k];
    if (index >= hit.best) continue;
    fcl::CollisionResultd result;
    if (fcl::collide(&impl.query, impl.halfspaces[k].get(), hit.request, result) > 0)
      hit.best = index;
  }
  impl.manager.collide(&impl.query, &hit, collectLowestHit);
  if (hit.best == std::numeric_limits<std::size_t>::max()) return std::nullopt;
  return Collision{hit.best, impl.models[hit.best]};
}

double CollisionChecker::distanceToNearest(const Eigen::Vector3d& centre, double radius) const {
  if (sphereCollides(centre, radius)) return 0.0;
  Impl& impl = *impl_;
  double best = std::numeric_limits<double>::infinity();
  // Halfspaces analytically: FCL 0.7 has no sphere-halfspace distance.
  for (const auto& [normal, offset] : impl.planes)
    best = std::min(best, normal.dot(centre) - offset - radius);
  if (!impl.solids.empty()) {
    fcl::DefaultDistanceData<double> data;
    impl.manager.distance(&impl.query, &data, fcl::DefaultDistanceFunction);
    best = std::min(best, data.result.min_distance);
  }
  return std::max(best, 0.0);
}

}  // namespace peacock::env
