#include "env/free_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "env/input_error.hpp"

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
  }
  return false;
}

PreparedShape prepare(const Shape& shape) {
  PreparedShape prepared;
  prepared.shape = &shape;
  prepared.world_to_shape = shape.pose.inverse();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (shape.type) {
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
      prepared.bounds.min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
      prepared.bounds.max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
      return prepared;
  }
  // World AABB of the rotated local box |R| * half, padded so boundary points stay inside.
  const Eigen::Vector3d extent = shape.pose.linear().cwiseAbs() * half;
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(1e-9) + 1e-12 * extent;
  prepared.bounds.min = shape.pose.translation() - extent - pad;
  prepared.bounds.max = shape.pose.translation() + extent + pad;
  return prepared;
}

bool insidePrepared(const PreparedShape& prepared, const Eigen::Vector3d& p) {
  return prepared.bounds.contains(p) && insideLocal(*prepared.shape, prepared.world_to_shape * p);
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

ShapeContainment::ShapeContainment(const World& world) {
  shapes_.reserve(world.shapes.size());
  for (const Shape& shape : world.shapes) shapes_.push_back(prepare(shape));
}

bool ShapeContainment::contains(const Eigen::Vector3d& p) const {
  return std::any_of(shapes_.begin(), shapes_.end(),
                     [&p](const Prepared& s) { return insidePrepared(s, p); });
}

bool pointInsideAnyShape(const World& world, const Eigen::Vector3d& p) {
  for (const Shape& shape : world.shapes)
    if (insideLocal(shape, shape.pose.inverse() * p)) return true;
  return false;
}

double trueFreeVolume(const World& world, const Aabb& bounds, double cell) {
  if (!std::isfinite(cell) || cell <= 0.0)
    throw InputError("", 0, "cell",
                     "expected a free-volume cell size > 0, got " + std::to_string(cell));
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !bounds.valid())
    throw InputError("", 0, "bounds", "expected finite bounds with max > min on every axis");

  std::vector<PreparedShape> shapes;
  shapes.reserve(world.shapes.size());
  for (const Shape& shape : world.shapes) shapes.push_back(prepare(shape));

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
