#include "env/world/free_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "env/core/input_error.hpp"
#include "env/world/mesh_containment.hpp"

namespace peacock::env {
namespace {

using PreparedShape = ShapeContainment::Prepared;

// Closed point-in-shape test in the shape's own frame.
bool insideLocal(const Shape& shape, const Eigen::Vector3d& q) {
  switch (shape.type) {
    case ShapeType::box:
      return (q.array().abs() <= 0.5 * shape.box_size.array()).all();
    case ShapeType::cylinder:
      return q.head<2>().squaredNorm() <= shape.radius * shape.radius &&
             std::abs(q.z()) <= 0.5 * shape.length;
    case ShapeType::sphere:
      return q.squaredNorm() <= shape.radius * shape.radius;
    case ShapeType::plane:
      return shape.plane_normal.dot(q) <= 0.0;
    case ShapeType::mesh:
      break;  // insidePrepared: the mesh's prepared containment
  }
  return false;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

PreparedShape prepare(const Shape& shape, double open_surface_band) {
  PreparedShape prepared;
  prepared.shape = &shape;
  prepared.world_to_shape = shape.pose.inverse();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_centre = Eigen::Vector3d::Zero();
  switch (shape.type) {
    case ShapeType::mesh: {
      if (!shape.mesh) throw InputError("", 0, shape.model, "mesh shape without triangles");
      prepared.mesh = std::make_shared<const MeshContainment>(shape.mesh, open_surface_band);
      if (prepared.mesh->unbounded()) {
        prepared.bounds.min = Eigen::Vector3d::Constant(-kInfinity);
        prepared.bounds.max = Eigen::Vector3d::Constant(kInfinity);
        return prepared;
      }
      half = 0.5 * (shape.mesh->max - shape.mesh->min) +
             Eigen::Vector3d::Constant(prepared.mesh->band());
      local_centre = 0.5 * (shape.mesh->max + shape.mesh->min);
      break;
    }
    case ShapeType::box:
      half = 0.5 * shape.box_size;
      break;
    case ShapeType::cylinder:
      half = Eigen::Vector3d(shape.radius, shape.radius, 0.5 * shape.length);
      break;
    case ShapeType::sphere:
      half = Eigen::Vector3d::Constant(shape.radius);
      break;
    case ShapeType::plane:
      prepared.bounds.min = Eigen::Vector3d::Constant(-kInfinity);
      prepared.bounds.max = Eigen::Vector3d::Constant(kInfinity);
      return prepared;
  }
  // World AABB of the rotated local box |R| * half, padded so boundary points stay inside.
  const Eigen::Vector3d extent = shape.pose.linear().cwiseAbs() * half;
  const Eigen::Vector3d centre = shape.pose * local_centre;
  const Eigen::Vector3d pad =
      Eigen::Vector3d::Constant(1e-9) + 1e-12 * (extent + centre.cwiseAbs());
  prepared.bounds.min = centre - extent - pad;
  prepared.bounds.max = centre + extent + pad;
  return prepared;
}

bool insidePrepared(const PreparedShape& prepared, const Eigen::Vector3d& p) {
  if (!prepared.bounds.contains(p)) return false;
  const Eigen::Vector3d q = prepared.world_to_shape * p;
  return prepared.mesh ? prepared.mesh->contains(q) : insideLocal(*prepared.shape, q);
}

// Cell centres along one axis and whether each is the clipped last cell.
struct Axis {
  std::vector<double> centres;
  double full_width = 0.0;
  double last_width = 0.0;  // equals full_width when the size is a whole multiple
};

Axis makeAxis(double lo, double hi, double cell) {
  Axis axis;
  const double size = hi - lo;
  // Tolerate rounding in size / cell so that 90 / 0.5 is 180 cells, not 181.
  const auto count = static_cast<std::int64_t>(std::max(1.0, std::ceil(size / cell - 1e-9)));
  axis.full_width = cell;
  axis.centres.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    const double a = lo + static_cast<double>(i) * cell;
    const double b = i + 1 == count ? hi : lo + static_cast<double>(i + 1) * cell;
    axis.centres.push_back(0.5 * (a + b));
    if (i + 1 == count) axis.last_width = b - a;
  }
  if (count == 1) axis.full_width = axis.last_width;
  return axis;
}

}  // namespace

ShapeContainment::ShapeContainment(const World& world, double open_surface_band)
    : open_surface_band_(open_surface_band) {
  shapes_.reserve(world.shapes.size());
  for (const Shape& shape : world.shapes) shapes_.push_back(prepare(shape, open_surface_band));
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  std::vector<std::size_t> bounded;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (!std::isfinite(shapes_[i].bounds.min.x())) {  // a plane or a cave shell
      unbounded_.push_back(i);
      continue;
    }
    bounded.push_back(i);
    lo = lo.cwiseMin(shapes_[i].bounds.min.head<2>());
    hi = hi.cwiseMax(shapes_[i].bounds.max.head<2>());
  }
  if (bounded.empty()) return;
  std::vector<XyBins::Item> items;
  items.reserve(bounded.size());
  for (const std::size_t i : bounded)
    items.push_back({shapes_[i].bounds.min.head<2>(), shapes_[i].bounds.max.head<2>(), i});
  bins_ = XyBins(lo, hi - lo, 64.0, items);
}

bool ShapeContainment::contains(const Eigen::Vector3d& p) const {
  for (const std::size_t i : unbounded_) {
    if (insidePrepared(shapes_[i], p)) return true;
  }
  if (bins_.empty()) return false;
  // Outside the bounded shapes' common x-y bounds no bounded shape holds p; inside, p's bin
  // lists every shape whose bounds hold p.
  if (!(p.x() >= bins_.origin().x() && p.y() >= bins_.origin().y())) return false;
  for (const std::size_t i : bins_.at(p.head<2>()))
    if (insidePrepared(shapes_[i], p)) return true;
  return false;
}

// Every shape tested, no bins: the reference ShapeContainment's bins are tested against.
bool pointInsideAnyShape(const World& world, const Eigen::Vector3d& p) {
  for (const Shape& shape : world.shapes)
    if (insidePrepared(prepare(shape, 0.0), p)) return true;
  return false;
}

namespace {

void checkFreeVolumeArguments(const Aabb& bounds, double cell) {
  if (!std::isfinite(cell) || cell <= 0.0)
    throw InputError("", 0, "cell",
                     "expected a free-volume cell size > 0, got " + std::to_string(cell));
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !bounds.valid())
    throw InputError("", 0, "bounds", "expected finite bounds with max > min on every axis");
}

}  // namespace

double trueFreeVolume(const World& world, const Aabb& bounds, double cell) {
  checkFreeVolumeArguments(bounds, cell);
  return trueFreeVolume(ShapeContainment(world, 0.5 * cell), bounds, cell);
}

double trueFreeVolume(const ShapeContainment& solid, const Aabb& bounds, double cell) {
  checkFreeVolumeArguments(bounds, cell);
  // An open surface counts in the cells whose centre lies within half a cell of it, so the
  // containment must have been built with that band (as the world overload builds it).
  if (solid.openSurfaceBand() != 0.5 * cell)
    throw std::invalid_argument(
        "trueFreeVolume: the containment's open-surface band is not cell / 2");
  const std::vector<PreparedShape>& shapes = solid.shapes();
  const std::array<Axis, 3> axes = {makeAxis(bounds.min.x(), bounds.max.x(), cell),
                                    makeAxis(bounds.min.y(), bounds.max.y(), cell),
                                    makeAxis(bounds.min.z(), bounds.max.z(), cell)};
  // Free cells counted per class (full or last cell on each axis): exact integer counts.
  std::array<std::int64_t, 8> free_count{};
  std::vector<const PreparedShape*> column;  // shapes overlapping the current x-y column
  column.reserve(shapes.size());
  const std::size_t nx = axes[0].centres.size();
  const std::size_t ny = axes[1].centres.size();
  const std::size_t nz = axes[2].centres.size();
  for (std::size_t i = 0; i < nx; ++i) {
    const double x = axes[0].centres[i];
    for (std::size_t j = 0; j < ny; ++j) {
      const double y = axes[1].centres[j];
      column.clear();
      for (const PreparedShape& s : shapes)
        if (x >= s.bounds.min.x() && x <= s.bounds.max.x() && y >= s.bounds.min.y() &&
            y <= s.bounds.max.y())
          column.push_back(&s);
      const int class_xy = (i + 1 == nx ? 1 : 0) | (j + 1 == ny ? 2 : 0);
      for (std::size_t k = 0; k < nz; ++k) {
        const Eigen::Vector3d p(x, y, axes[2].centres[k]);
        const bool occupied =
            std::any_of(column.begin(), column.end(),
                        [&p](const PreparedShape* s) { return insidePrepared(*s, p); });
        if (!occupied) ++free_count[static_cast<std::size_t>(class_xy | (k + 1 == nz ? 4 : 0))];
      }
    }
  }
  double volume = 0.0;
  for (int c = 0; c < 8; ++c) {
    const double wx = (c & 1) ? axes[0].last_width : axes[0].full_width;
    const double wy = (c & 2) ? axes[1].last_width : axes[1].full_width;
    const double wz = (c & 4) ? axes[2].last_width : axes[2].full_width;
    volume += static_cast<double>(free_count[static_cast<std::size_t>(c)]) * wx * wy * wz;
  }
  return volume;
}

}  // namespace peacock::env
