#include "planners/rrt/exploration_tree.hpp"

#include <limits>
#include <stdexcept>
#include <unordered_map>

#include <ompl/base/Goal.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

namespace peacock::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector3d toVector(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1], s->values[2]};
}

void setState(ob::State* state, const Eigen::Vector3d& p) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < 3; ++i) s->values[i] = p[i];
}

// Exploration has no goal: never satisfied, infinitely far (so OMPL keeps no approximate one).
class NoGoal : public ob::Goal {
 public:
  explicit NoGoal(const ob::SpaceInformationPtr& si) : Goal(si) {}
  bool isSatisfied(const ob::State*) const override { return false; }
  bool isSatisfied(const ob::State*, double* distance) const override {
    if (distance != nullptr) *distance = std::numeric_limits<double>::infinity();
    return false;
  }
};

// Motions (RRT's or RRTstar's) in list order -> vertices with parent indices.
template <typename Motion>
std::vector<TreeVertex> verticesOf(const std::vector<Motion*>& motions) {
  std::unordered_map<const Motion*, int> index;
  for (std::size_t i = 0; i < motions.size(); ++i) index[motions[i]] = static_cast<int>(i);
  std::vector<TreeVertex> out(motions.size());
  for (std::size_t i = 0; i < motions.size(); ++i) {
    out[i].position = toVector(motions[i]->state);
    out[i].parent = motions[i]->parent == nullptr ? -1 : index.at(motions[i]->parent);
  }
  return out;
}

template <typename Motion>
int indexOf(const std::vector<Motion*>& motions, const Motion* motion) {
  for (std::size_t i = 0; i < motions.size(); ++i) {
    if (motions[i] == motion) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* toString(TreeKind kind) { return kind == TreeKind::rrt ? "rrt" : "rrtstar"; }

// What the tree needs from either OMPL planner: its motions, in the order the linear
// nearest-neighbour structure holds them (insertion order).
class ExplorationTree::Backend {
 public:
  virtual ~Backend() = default;
  virtual ob::Planner& planner() = 0;
  virtual std::size_t count() const = 0;
  virtual std::vector<TreeVertex> list() const = 0;
  virtual int nearestIndex(const Eigen::Vector3d& p) const = 0;
  virtual void addChild(int parent, const Eigen::Vector3d& p) = 0;
};

// The Backend calls both OMPL planners answer alike: their motions are listed from nn_.
template <typename OmplPlanner>
class ExplorationTree::ListedMotions : public OmplPlanner, public ExplorationTree::Backend {
 public:
  explicit ListedMotions(const ob::SpaceInformationPtr& si) : OmplPlanner(si) {}
  ob::Planner& planner() override { return *this; }
  std::size_t count() const override { return this->nn_ ? this->nn_->size() : 0; }
  std::vector<TreeVertex> list() const override { return verticesOf(motions()); }
  int nearestIndex(const Eigen::Vector3d& p) const override {
    Motion query(this->si_);
    setState(query.state, p);
    const Motion* nearest = this->nn_->nearest(&query);
    this->si_->freeState(query.state);
    return indexOf(motions(), nearest);
  }

 protected:
  using Motion = typename OmplPlanner::Motion;
  std::vector<Motion*> motions() const {
    std::vector<Motion*> out;
    this->nn_->list(out);
    return out;
  }
};

class ExplorationTree::RrtBackend : public ExplorationTree::ListedMotions<og::RRT> {
 public:
  RrtBackend(const ob::SpaceInformationPtr& si, double range) : ListedMotions(si) {
    setRange(range);
    setGoalBias(0.0);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
  void addChild(int parent, const Eigen::Vector3d& p) override {
    const std::vector<Motion*> listed = motions();
    auto* motion = new Motion(si_);
    setState(motion->state, p);
    motion->parent = listed.at(static_cast<std::size_t>(parent));
    nn_->add(motion);  // RRT::freeMemory deletes every motion in nn_
  }
};

class ExplorationTree::RrtStarBackend : public ExplorationTree::ListedMotions<og::RRTstar> {
 public:
  RrtStarBackend(const ob::SpaceInformationPtr& si, double range, double rewire_factor)
      : ListedMotions(si) {
    setRange(range);
    setGoalBias(0.0);
    setKNearest(false);  // r-nearest: the rewiring radius never exceeds the range
    setRewireFactor(rewire_factor);
  }
  void addChild(int parent, const Eigen::Vector3d& p) override {
    const std::vector<Motion*> listed = motions();
    auto* motion = new Motion(si_);
    setState(motion->state, p);
    Motion* parent_motion = listed.at(static_cast<std::size_t>(parent));
    motion->parent = parent_motion;
    motion->incCost = opt_->motionCost(parent_motion->state, motion->state);
    motion->cost = opt_->combineCosts(parent_motion->cost, motion->incCost);
    parent_motion->children.push_back(motion);
    nn_->add(motion);  // RRTstar::freeMemory deletes every motion in nn_
  }
  // The linear structure must be in place before setup() (which needs the problem).
  void useLinearNeighbours() { setNearestNeighbors<ompl::NearestNeighborsLinear>(); }
};

ExplorationTree::ExplorationTree(TreeKind kind, const ob::SpaceInformationPtr& si, double range,
                                 double rewire_factor)
    : kind_(kind), si_(si), range_(range) {
  if (!(range > 0.0)) throw std::invalid_argument("ExplorationTree: range must be > 0");
  if (kind == TreeKind::rrt) {
    backend_ = std::make_unique<RrtBackend>(si, range);
  } else {
    backend_ = std::make_unique<RrtStarBackend>(si, range, rewire_factor);
  }
}

ExplorationTree::~ExplorationTree() = default;

bool ExplorationTree::start(const Eigen::Vector3d& root) {
  ob::ScopedState<> state(si_->getStateSpace());
  setState(state.get(), root);
  if (!si_->satisfiesBounds(state.get()) || !si_->isValid(state.get())) return false;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
  pdef->addStartState(state);
  pdef->setGoal(std::make_shared<NoGoal>(si_));
  ob::Planner& planner = backend_->planner();
  planner.setProblemDefinition(pdef);
  // (RRTstar's setup needs the problem; setNearestNeighbors runs it.)
  if (auto* star = dynamic_cast<RrtStarBackend*>(backend_.get())) star->useLinearNeighbours();
  // A solve with no iterations only inserts the start state.
  planner.solve(ob::PlannerTerminationCondition([] { return true; }));
  return backend_->count() == 1;
}

int ExplorationTree::insertNearest(const Eigen::Vector3d& p) {
  if (backend_->count() == 0) return -1;
  const int parent = backend_->nearestIndex(p);
  const Eigen::Vector3d from = backend_->list()[static_cast<std::size_t>(parent)].position;
  Eigen::Vector3d to = p;
  const double length = (to - from).norm();
  if (length < 1e-9) return -1;  // already in the tree
  if (length > range_) to = from + (to - from) * (range_ / length);
  ob::ScopedState<> a(si_->getStateSpace());
  ob::ScopedState<> b(si_->getStateSpace());
  setState(a.get(), from);
  setState(b.get(), to);
  if (!si_->satisfiesBounds(b.get()) || !si_->checkMotion(a.get(), b.get())) return -1;
  backend_->addChild(parent, to);
  return static_cast<int>(backend_->count()) - 1;
}

std::uint64_t ExplorationTree::grow(std::size_t target_nodes, std::uint64_t max_samples) {
  if (backend_->count() == 0) return 0;
  std::uint64_t samples = 0;
  // OMPL's loop evaluates the condition once per sample.
  backend_->planner().solve(ob::PlannerTerminationCondition([&] {
    if (backend_->count() >= target_nodes || samples >= max_samples) return true;
    ++samples;
    return false;
  }));
  return samples;
}

std::size_t ExplorationTree::size() const { return backend_->count(); }

std::vector<TreeVertex> ExplorationTree::vertices() const { return backend_->list(); }

}  // namespace peacock::planners
