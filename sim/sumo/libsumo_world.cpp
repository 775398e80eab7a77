// SumoWorld over libsumo (in-process). The bridge logic is in sim/sumo/backend.hpp.
#include <libsumo/libsumo.h>
namespace sumo_api = libsumo;
#define BEVSIM_SUMO_BACKEND in_process
#include "sim/sumo/backend.hpp"

#include <atomic>

namespace bevsim {

double yaw_from_sumo_angle(double angle_deg) { return wrap_angle(M_PI / 2.0 - angle_deg * M_PI / 180.0); }

double sumo_angle_from_yaw(double yaw_rad) {
  double deg = 90.0 - yaw_rad * 180.0 / M_PI;
  deg = std::fmod(deg, 360.0);
  if (deg < 0.0) deg += 360.0;
  return deg;
}

Pose pose_from_sumo(double front_x, double front_y, double angle_deg, double length_m) {
  Pose pose;
  pose.yaw = yaw_from_sumo_angle(angle_deg);
  pose.x = front_x - 0.5 * length_m * std::cos(pose.yaw);
  pose.y = front_y - 0.5 * length_m * std::sin(pose.yaw);
  return pose;
}

Vec2 sumo_front_from_pose(const Pose& centre, double length_m) {
  return centre.position() + 0.5 * length_m * centre.heading();
}

std::optional<Pose> centre_trailing_front(const Pose& last, const Vec2& front, double lane_travel_m, double length_m) {
  const double half = 0.5 * length_m;
  const Vec2 step = front - sumo_front_from_pose(last, length_m);
  if (!(step.norm() <= kTrailingJumpM)) return std::nullopt;
  const Vec2 left(-std::sin(last.yaw), std::cos(last.yaw));
  const double sideways = step.dot(left);
  const double lane_change =
      std::min(std::abs(sideways), std::sqrt(std::max(0.0, step.squaredNorm() - lane_travel_m * lane_travel_m)));
  const Vec2 shifted = last.position() + std::copysign(lane_change, sideways) * left;
  const Vec2 towards = front - shifted;
  const double reach = towards.norm();
  if (!(reach > 1e-9)) return std::nullopt;
  const Vec2 heading = towards / reach;
  Pose pose;
  pose.x = front.x() - half * heading.x();
  pose.y = front.y() - half * heading.y();
  pose.yaw = std::atan2(heading.y(), heading.x());
  return pose;
}

namespace detail {
std::unique_ptr<SumoBackend> make_gui_backend(const Scenario& scenario, int seed, const SumoOptions& options);
}

namespace {
// libsumo keeps one simulation per process: refuse a second concurrent world.
std::atomic<bool> world_open{false};
}  // namespace

RoadMap load_road_map(const std::string& network_path) {
  if (world_open.exchange(true))
    throw Error(network_path + ": cannot read the road map while a SumoWorld is open in this process");
  RoadMap map;
  try {
    if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    libsumo::Simulation::start({"sumo", "--net-file", network_path, "--no-step-log", "true", "--no-warnings",
                                "true", "--duration-log.disable", "true"});
    std::vector<detail::in_process::ControlledLane> controlled;
    detail::in_process::read_road_map_from_sumo(map, controlled);
    libsumo::Simulation::close();
  } catch (const std::exception& e) {
    try {
      if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    } catch (...) {
    }
    world_open = false;
    throw Error(network_path + ": SUMO cannot read the network: " + e.what());
  }
  world_open = false;
  return map;
}

struct SumoWorld::Impl {
  Scenario scenario;
  int seed;
  std::unique_ptr<detail::SumoBackend> backend;
};

SumoWorld::SumoWorld(const Scenario& scenario, int seed, const SumoOptions& options) {
  if (world_open.exchange(true))
    throw Error("scenario " + scenario.name + ": another SumoWorld is open in this process (libsumo holds one)");
  try {
    impl_ = std::make_unique<Impl>(Impl{scenario, seed, nullptr});
    if (options.gui) {
      impl_->backend = detail::make_gui_backend(scenario, seed, options);
    } else {
      impl_->backend = std::make_unique<detail::in_process::Backend>(scenario, seed, options);
    }
  } catch (...) {
    world_open = false;
    throw;
  }
}

SumoWorld::~SumoWorld() {
  impl_.reset();
  world_open = false;
}

const RoadMap& SumoWorld::road_map() const { return impl_->backend->road_map(); }
Frame SumoWorld::frame() const { return impl_->backend->frame(); }
void SumoWorld::step() { impl_->backend->step(); }
double SumoWorld::time() const { return impl_->backend->time(); }
long SumoWorld::ticks() const { return impl_->backend->ticks(); }
bool SumoWorld::ego_present() const { return impl_->backend->ego_present(); }
std::vector<std::string> SumoWorld::ego_route() const { return impl_->backend->ego_route(); }
std::vector<std::string> SumoWorld::vehicle_route(const std::string& id) const { return impl_->backend->vehicle_route(id); }
VehicleDynamics SumoWorld::ego_dynamics() const { return impl_->backend->ego_dynamics(); }
void SumoWorld::place_ego(const Pose& centre) { impl_->backend->place_ego(centre); }
std::vector<std::string> SumoWorld::replay_background(const std::vector<Actor>& actors) { return impl_->backend->replay_background(actors); }
const Scenario& SumoWorld::scenario() const { return impl_->scenario; }
int SumoWorld::seed() const { return impl_->seed; }

}  // namespace bevsim
