// The SUMO bridge's implementation, written once against the libsumo API and compiled twice:
// sim/sumo/libsumo_world.cpp compiles it with `sumo_api = libsumo` (in-process) and
// sim/sumo/libtraci_world.cpp with `sumo_api = libtraci` (a sumo-gui process). libsumo and libtraci
// are the same headers compiled into two namespaces, so they cannot share a translation unit.
//
// Before including: include <libsumo/libsumo.h> or <libsumo/libtraci.h>, define
// `namespace sumo_api = ...;` and BEVSIM_SUMO_BACKEND (the namespace name for this copy).
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "sim/sumo/backend_api.hpp"
#include "sim/world/error.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim::detail::BEVSIM_SUMO_BACKEND {

// s, how long SUMO's lane changes take (`--lanechange.duration`): SUMO changes lanes in one
// tick by default, a 3 m sideways jump that no planner can follow and that a model learns as a
// teleport. See docs/DESIGN.md for the choice against the sublane model.
inline constexpr double kLaneChangeDurationS = 4.0;

inline Polyline to_polyline(const libsumo::TraCIPositionVector& shape) {
  Polyline out;
  out.reserve(shape.value.size());
  for (const auto& p : shape.value) out.emplace_back(p.x, p.y);
  return out;
}

inline bool is_crossing_lane(const std::string& lane_id) {
  // SUMO names crossings ":<junction>_c<k>_0" and walking areas ":<junction>_w<k>_0".
  const auto pos = lane_id.rfind("_c");
  return !lane_id.empty() && lane_id[0] == ':' && pos != std::string::npos && pos + 2 < lane_id.size() &&
         std::isdigit(static_cast<unsigned char>(lane_id[pos + 2]));
}
inline bool is_walkingarea_lane(const std::string& lane_id) {
  const auto pos = lane_id.rfind("_w");
  return !lane_id.empty() && lane_id[0] == ':' && pos != std::string::npos && pos + 2 < lane_id.size() &&
         std::isdigit(static_cast<unsigned char>(lane_id[pos + 2]));
}

inline ActorKind kind_from_vclass(const std::string& vclass) {
  if (vclass == "pedestrian") return ActorKind::pedestrian;
  if (vclass == "bicycle" || vclass == "moped") return ActorKind::cyclist;
  return ActorKind::vehicle;
}

// One incoming lane of a traffic light and the signal indices of its links.
struct ControlledLane {
  std::string tls_id;
  std::string lane_id;
  std::vector<int> link_indices;
};

// Reads the static network from the running simulation, and the incoming lanes of every
// traffic light with their signal indices.
inline void read_road_map_from_sumo(RoadMap& map, std::vector<ControlledLane>& controlled_lanes) {
  std::set<std::string> signalized;
  std::map<std::string, ControlledLane> controlled;
  for (const std::string& tls : sumo_api::TrafficLight::getIDList()) {
    const auto links = sumo_api::TrafficLight::getControlledLinks(tls);
    for (std::size_t index = 0; index < links.size(); ++index) {
      for (const libsumo::TraCILink& link : links[index]) {
        if (link.fromLane.empty() || link.fromLane[0] == ':') continue;  // walking areas
        ControlledLane& lane = controlled[tls + "|" + link.fromLane];
        lane.tls_id = tls;
        lane.lane_id = link.fromLane;
        lane.link_indices.push_back(static_cast<int>(index));
        signalized.insert(link.fromLane);
      }
    }
  }
  for (auto& [key, lane] : controlled) controlled_lanes.push_back(lane);

  for (const std::string& id : sumo_api::Lane::getIDList()) {
    if (is_walkingarea_lane(id)) continue;
    const Polyline shape = to_polyline(sumo_api::Lane::getShape(id));
    if (shape.size() < 2) continue;
    const double width = sumo_api::Lane::getWidth(id);
    const std::vector<std::string> allowed = sumo_api::Lane::getAllowed(id);
    const bool pedestrian_only = allowed.size() == 1 && allowed[0] == "pedestrian";
    if (is_crossing_lane(id)) {
      map.crosswalks.push_back({id, shape, width, {}});
      continue;
    }
    Lane lane;
    lane.id = id;
    lane.edge_id = sumo_api::Lane::getEdgeID(id);
    lane.centreline = shape;
    lane.width = width;
    lane.max_speed = sumo_api::Lane::getMaxSpeed(id);
    lane.internal = id[0] == ':';
    lane.drivable = !pedestrian_only && (allowed.empty() || std::count(allowed.begin(), allowed.end(), "passenger"));
    for (const libsumo::TraCIConnection& c : sumo_api::Lane::getLinks(id)) {
      const std::string next = c.approachedInternal.empty() ? c.approachedLane : c.approachedInternal;
      if (!next.empty()) lane.successors.push_back(next);
    }
    if (!lane.internal && lane.drivable && !lane.successors.empty()) {
      const Vec2 end = shape.back(), before = shape[shape.size() - 2];
      Vec2 dir = end - before;
      if (dir.norm() > 1e-9) dir.normalize();
      const Vec2 left(-dir.y(), dir.x());
      map.stop_lines.push_back({id, end + 0.5 * width * left, end - 0.5 * width * left, signalized.count(id) > 0});
    }
    map.lanes.push_back(std::move(lane));
  }
  for (const std::string& id : sumo_api::Junction::getIDList()) {
    if (id.empty() || id[0] == ':') continue;
    Polygon poly = to_polyline(sumo_api::Junction::getShape(id));
    if (poly.size() >= 3) map.junctions.push_back({id, std::move(poly)});
  }
  map.finalize();
}

// Copies what is written to stderr while it lives into memory, and passes it on to the real
// stderr when it ends. libsumo writes SUMO's own error lines (the file and line of a broken
// network) to stderr, while its exception says only "Process Error": the copy goes into the
// message.
class StderrCopy {
 public:
  StderrCopy() {
    std::fflush(stderr);
    fd_ = ::memfd_create("bevsim-sumo-stderr", MFD_CLOEXEC);
    saved_ = fd_ < 0 ? -1 : ::dup(2);
    if (saved_ >= 0) ::dup2(fd_, 2);
  }
  ~StderrCopy() { finish(); }
  StderrCopy(const StderrCopy&) = delete;
  StderrCopy& operator=(const StderrCopy&) = delete;

  // Restores stderr (once) and returns what was written meanwhile, also passed on to it.
  const std::string& finish() {
    if (saved_ >= 0) {
      std::cerr.flush();
      std::fflush(stderr);
      ::dup2(saved_, 2);
      ::close(saved_);
      saved_ = -1;
      char buf[4096];
      for (off_t at = 0;;) {
        const ssize_t n = ::pread(fd_, buf, sizeof buf, at);
        if (n <= 0) break;
        text_.append(buf, static_cast<std::size_t>(n));
        at += n;
      }
      if (!text_.empty() && ::write(2, text_.data(), text_.size()) < 0) {
      }
    }
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return text_;
  }
  // The first error line SUMO wrote and its "In file" / "At line" lines, on one line.
  std::string sumo_error() {
    const std::string& all = finish();
    const std::size_t start = all.find("Error: ");
    if (start == std::string::npos) return "";
    std::string out;
    for (std::size_t i = start; i < all.size() && out.size() < 600; ++i) {
      const char c = all[i];
      if (c == '\n') {
        const std::size_t next = all.find_first_not_of(' ', i + 1);
        // SUMO continues an error on lines that start with a space.
        if (next == std::string::npos || next == i + 1 || all.compare(next, 6, "Error:") == 0) break;
        out += ' ';
        i = next - 1;
      } else {
        out += c;
      }
    }
    return out;
  }

 private:
  int fd_ = -1, saved_ = -1;
  std::string text_;
};

class Backend final : public SumoBackend {
 public:
  Backend(const Scenario& scenario, int seed, const SumoOptions& options)
      : scenario_(scenario), options_(options) {
    if (sumo_api::Simulation::isLoaded()) sumo_api::Simulation::close();
    std::vector<std::string> args = {options.gui ? "sumo-gui" : "sumo",
                                     "--net-file", scenario.network,
                                     "--seed", std::to_string(seed),
                                     "--step-length", fmt(scenario.step_length_s),
                                     "--collision.action", "warn",
                                     "--time-to-teleport", "-1",
                                     "--no-step-log", "true",
                                     "--no-warnings", "true",
                                     "--duration-log.disable", "true"};
    if (!scenario.routes.empty()) {
      args.push_back("--route-files");
      args.push_back(join(scenario.routes));
    }
    if (!scenario.additional.empty()) {
      args.push_back("--additional-files");
      args.push_back(join(scenario.additional));
    }
    if (options.gui) {
      args.push_back("--start");
      args.push_back("--quit-on-end");
    }
    // Lane changes take time (docs/DESIGN.md, "SUMO settings that bevsim owns"), unless the
    // scenario picks its own lane-change model.
    if (!scenario.sets_sumo_option("--lanechange.duration") && !scenario.sets_sumo_option("--lateral-resolution")) {
      args.push_back("--lanechange.duration");
      args.push_back(fmt(kLaneChangeDurationS));
    }
    args.insert(args.end(), scenario.sumo_args.begin(), scenario.sumo_args.end());
    StderrCopy sumo_stderr;
    try {
      call("Simulation::start", [&] { sumo_api::Simulation::start(args); });
    } catch (const Error& e) {
      const std::string said = sumo_stderr.sumo_error();
      if (said.empty()) throw;
      throw Error("scenario " + scenario_.name + " (" + scenario_.file + "): SUMO could not start: " + said);
    }
    sumo_stderr.finish();
    call("reading the road map", [&] { read_road_map(); });
    call("adding the ego", [&] { add_ego(); });
    call("waiting for the ego", [&] { wait_for_ego(); });
  }

  ~Backend() override {
    try {
      if (sumo_api::Simulation::isLoaded()) sumo_api::Simulation::close();
    } catch (...) {
      // Closing a simulation that already failed must not throw out of a destructor.
    }
  }

  const RoadMap& road_map() const override { return map_; }
  double time() const override { return static_cast<double>(ticks_) * scenario_.step_length_s; }
  long ticks() const override { return ticks_; }
  bool ego_present() const override { return ego_present_; }
  std::vector<std::string> ego_route() const override { return ego_route_; }
  std::vector<std::string> vehicle_route(const std::string& id) const override {
    std::vector<std::string> route;
    call("route of vehicle " + id, [&] { route = sumo_api::Vehicle::getRoute(id); });
    return route;
  }
  VehicleDynamics ego_dynamics() const override { return ego_dynamics_; }

  Frame frame() const override {
    Frame f;
    f.t = time();
    call("snapshot", [&] {
      const std::vector<std::string> vehicles = sumo_api::Vehicle::getIDList();
      const std::vector<std::string> persons = sumo_api::Person::getIDList();
      refresh_known(vehicles, known_vehicles_, [&](const std::string& id) {
        const auto& [length, width] = vehicle_geometry(id);
        return KnownActor{id, kinds_.at(id), length, width, Pose{}, 0.0, 0.0, -1};
      });
      refresh_known(persons, known_persons_, [&](const std::string& id) {
        const auto& [length, width] = person_geometry(id);
        return KnownActor{id, ActorKind::pedestrian, length, width, Pose{}, 0.0, 0.0, -1};
      });
      f.actors.reserve(vehicles.size() + persons.size());
      for (KnownActor& known : known_vehicles_) {
        if (known.id == scenario_.ego.id) {
          f.ego = read_vehicle(known);
        } else {
          f.actors.push_back(read_vehicle(known));
        }
      }
      const std::ptrdiff_t persons_from = static_cast<std::ptrdiff_t>(f.actors.size());
      for (const KnownActor& known : known_persons_) f.actors.push_back(read_person(known));
      // Frames list actors by id. SUMO keeps vehicles and persons in maps by id, so each list
      // comes sorted and a merge is enough; a sort stays for a SUMO that does otherwise.
      const auto by_id = [](const Actor& a, const Actor& b) { return a.id < b.id; };
      const auto split = f.actors.begin() + persons_from;
      if (std::is_sorted(f.actors.begin(), split, by_id) && std::is_sorted(split, f.actors.end(), by_id))
        std::inplace_merge(f.actors.begin(), split, f.actors.end(), by_id);
      else
        std::sort(f.actors.begin(), f.actors.end(), by_id);
      read_signals(f.signals);
    });
    if (!ego_present_) f.ego.id = scenario_.ego.id;
    return f;
  }

  void step() override {
    call("Simulation::step", [&] {
      sumo_api::Simulation::step();
      ++ticks_;
      refresh_ego_presence();
    });
  }

  void place_ego(const Pose& centre) override {
    if (!ego_present_) return;
    const double length = vehicle_geometry(scenario_.ego.id).first;
    place(scenario_.ego.id, centre, length);
  }

  std::vector<std::string> replay_background(const std::vector<Actor>& actors) override {
    std::vector<std::string> missing;
    call("replaying the background", [&] {
      const std::vector<std::string> vehicles = sumo_api::Vehicle::getIDList();
      const std::vector<std::string> persons = sumo_api::Person::getIDList();
      const std::set<std::string> in_vehicles(vehicles.begin(), vehicles.end());
      const std::set<std::string> in_persons(persons.begin(), persons.end());
      std::set<std::string> wanted;
      for (const Actor& a : actors) {
        if (a.id == scenario_.ego.id) continue;
        wanted.insert(a.id);
        if (in_vehicles.count(a.id)) {
          if (replayed_.insert(a.id).second) {
            sumo_api::Vehicle::setSpeedMode(a.id, 0);
            sumo_api::Vehicle::setLaneChangeMode(a.id, 0);
          }
          place(a.id, a.pose, vehicle_geometry(a.id).first);
        } else if (in_persons.count(a.id)) {
          const Vec2 front = sumo_front_from_pose(a.pose, person_geometry(a.id).first);
          sumo_api::Person::moveToXY(a.id, "", front.x(), front.y(), sumo_angle_from_yaw(a.pose.yaw), 2);
        } else {
          missing.push_back(a.id);
        }
      }
      for (const std::string& id : vehicles)
        if (id != scenario_.ego.id && !wanted.count(id)) sumo_api::Vehicle::remove(id);
      for (const std::string& id : persons)
        if (!wanted.count(id)) sumo_api::Person::remove(id);
    });
    return missing;
  }

 private:
  template <class F>
  void call(const std::string& what, F&& f) const {
    try {
      f();
    } catch (const Error&) {
      throw;
    } catch (const libsumo::TraCIException& e) {
      throw Error("scenario " + scenario_.name + " (" + scenario_.file + "): SUMO " + what + ": " + e.what());
    } catch (const std::exception& e) {
      throw Error("scenario " + scenario_.name + " (" + scenario_.file + "): SUMO " + what + ": " + e.what());
    }
  }

  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
    return out;
  }

  // Length and width never change for a vehicle or a person, so they are read once.
  const std::pair<double, double>& vehicle_geometry(const std::string& id) const {
    auto it = geometry_.find(id);
    if (it == geometry_.end()) {
      it = geometry_.emplace(id, std::make_pair(sumo_api::Vehicle::getLength(id), sumo_api::Vehicle::getWidth(id))).first;
      kinds_.emplace(id, kind_from_vclass(sumo_api::Vehicle::getVehicleClass(id)));
    }
    return it->second;
  }
  const std::pair<double, double>& person_geometry(const std::string& id) const {
    auto it = person_geometry_.find(id);
    if (it == person_geometry_.end())
      it = person_geometry_.emplace(id, std::make_pair(sumo_api::Person::getLength(id), sumo_api::Person::getWidth(id))).first;
    return it->second;
  }

  // What never changes for an actor, kept for the ids of the last snapshot, and where the
  // centre of a vehicle that SUMO drives was (see read_vehicle).
  struct KnownActor {
    std::string id;
    ActorKind kind = ActorKind::vehicle;
    double length = 0.0, width = 0.0;
    Pose pose;              // the vehicle's pose, speed and acceleration in the snapshot of tick `pose_tick`
    double speed = 0.0, accel = 0.0;
    long pose_tick = -1;    // -1 before the first snapshot
  };

  // Makes `known` hold the actors of `ids`, in their order. Both lists come sorted from SUMO, so
  // one walk beside the last snapshot's list finds every id that stayed, and only new ids are
  // looked up (`lookup`). Unsorted lists are still right, only slower.
  template <class Lookup>
  void refresh_known(const std::vector<std::string>& ids, std::vector<KnownActor>& known, Lookup&& lookup) const {
    known_scratch_.clear();
    auto old = known.begin();
    for (const std::string& id : ids) {
      while (old != known.end() && old->id < id) ++old;
      if (old != known.end() && old->id == id)
        known_scratch_.push_back(std::move(*old++));
      else
        known_scratch_.push_back(lookup(id));
    }
    known.swap(known_scratch_);
  }

  // A vehicle that SUMO drives has its pose follow its front bumper (centre_trailing_front):
  // SUMO's angle snaps where a car's back passes from one lane's shape to the next (junction
  // exits), which swung the centre sideways by up to a metre in one tick. A vehicle that bevsim
  // places (the ego in the closed loop, a replayed background) keeps the angle it was given.
  Actor read_vehicle(KnownActor& known) const {
    Actor a;
    a.id = known.id;
    a.kind = known.kind;
    a.length = known.length;
    a.width = known.width;
    const libsumo::TraCIPosition p = sumo_api::Vehicle::getPosition(known.id);
    a.speed = sumo_api::Vehicle::getSpeed(known.id);
    const bool placed = (options_.ego_mode == EgoMode::external && known.id == scenario_.ego.id) ||
                        (!replayed_.empty() && replayed_.count(known.id) > 0);
    const bool seen = !placed && known.pose_tick >= 0;  // SUMO drives it, and a snapshot saw it
    if (seen && known.pose_tick == ticks_) {  // a second snapshot of the same tick
      a.pose = known.pose;
      a.accel = known.accel;
      return a;
    }
    const std::optional<Pose> followed =
        seen ? centre_trailing_front(known.pose, Vec2(p.x, p.y),
                                     std::max(known.speed, a.speed) * scenario_.step_length_s *
                                         static_cast<double>(ticks_ - known.pose_tick),
                                     known.length)
             : std::nullopt;
    a.pose = followed ? *followed : pose_from_sumo(p.x, p.y, sumo_api::Vehicle::getAngle(known.id), known.length);
    // SUMO's acceleration of a car it drives is its speed's change over the tick, computed the
    // same way (checked equal to the bit on 110,474 recorded steps), so only a car seen for the
    // first time, or placed, asks SUMO for it: one getter less per car and tick.
    a.accel = seen && known.pose_tick == ticks_ - 1 ? (a.speed - known.speed) / scenario_.step_length_s
                                                    : sumo_api::Vehicle::getAcceleration(known.id);
    known.pose = a.pose;
    known.speed = a.speed;
    known.accel = a.accel;
    known.pose_tick = ticks_;
    return a;
  }

  Actor read_person(const KnownActor& known) const {
    Actor a;
    a.id = known.id;
    a.kind = ActorKind::pedestrian;
    a.length = known.length;
    a.width = known.width;
    const libsumo::TraCIPosition p = sumo_api::Person::getPosition(known.id);
    a.pose = pose_from_sumo(p.x, p.y, sumo_api::Person::getAngle(known.id), a.length);
    a.speed = sumo_api::Person::getSpeed(known.id);
    return a;
  }

  // The signal state of every controlled lane. It is worked out again only when a traffic
  // light's state string changed since the last snapshot.
  void read_signals(std::vector<SignalState>& out) const {
    bool changed = signals_.empty() && !controlled_.empty();
    for (std::size_t i = 0; i < tls_ids_.size(); ++i) {
      std::string state = sumo_api::TrafficLight::getRedYellowGreenState(tls_ids_[i]);
      if (state != tls_states_[i]) {
        tls_states_[i] = std::move(state);
        changed = true;
      }
    }
    if (changed) {
      signals_.clear();
      for (std::size_t lane = 0; lane < controlled_.size(); ++lane) {
        const std::string& state = tls_states_[tls_of_lane_[lane]];
        // The most permissive link wins: green > yellow > red (see SignalState).
        int best = -1;
        for (int index : controlled_[lane].link_indices) {
          if (index < 0 || index >= static_cast<int>(state.size())) continue;
          const char c = state[static_cast<std::size_t>(index)];
          const int rank = (c == 'G' || c == 'g' || c == 'o' || c == 'O') ? 2 : (c == 'y' || c == 'Y') ? 1 : 0;
          best = std::max(best, rank);
        }
        if (best < 0) continue;
        signals_.push_back({controlled_[lane].lane_id,
                            best == 2 ? SignalColor::green : best == 1 ? SignalColor::yellow : SignalColor::red});
      }
    }
    out = signals_;
  }

  void place(const std::string& id, const Pose& centre, double length) {
    call("Vehicle::moveToXY(" + id + ")", [&] {
      reinsert_on_internal_lane(id);
      const Vec2 front = sumo_front_from_pose(centre, length);
      sumo_api::Vehicle::moveToXY(id, "", -1, front.x(), front.y(), sumo_angle_from_yaw(centre.yaw), 2);
    });
  }

  // Works around an abort of SUMO 1.15 (Debian's build has assertions on). A moveToXY that maps a
  // vehicle onto the junction-internal lane it is already on only sets its position
  // (MSVehicle::Influencer::postProcessRemoteControl, keep-lane branch), so the lanes its back
  // still covers (its "further lanes") go stale. On internal lanes shorter than the car, common
  // in OpenStreetMap imports, the next step then fails `MSVehicle::getBackPositionOnLane:
  // Assertion 'false'` and takes the process down. Re-inserting the vehicle where it is makes
  // SUMO recompute them. A same-lane moveTo is not enough (libsumo short-cuts it), so it goes
  // through the next lane of its route and back. See docs/sumo-notes.md, section 2.
  void reinsert_on_internal_lane(const std::string& id) {
    const std::string lane = sumo_api::Vehicle::getLaneID(id);
    if (lane.empty() || lane[0] != ':') return;
    const double pos = sumo_api::Vehicle::getLanePosition(id);
    const std::vector<std::string> route = sumo_api::Vehicle::getRoute(id);
    const auto from = route.begin() + std::clamp<std::ptrdiff_t>(sumo_api::Vehicle::getRouteIndex(id), 0,
                                                                 static_cast<std::ptrdiff_t>(route.size()));
    for (const libsumo::TraCIConnection& link : sumo_api::Lane::getLinks(lane)) {
      if (std::find(from, route.end(), sumo_api::Lane::getEdgeID(link.approachedLane)) == route.end()) continue;
      sumo_api::Vehicle::moveTo(id, link.approachedLane, 0.0);
      sumo_api::Vehicle::moveTo(id, lane, pos);
      return;
    }
  }

  void read_road_map() {
    read_road_map_from_sumo(map_, controlled_);
    for (const ControlledLane& lane : controlled_) {
      const auto at = std::find(tls_ids_.begin(), tls_ids_.end(), lane.tls_id);
      tls_of_lane_.push_back(static_cast<std::size_t>(at - tls_ids_.begin()));
      if (at == tls_ids_.end()) tls_ids_.push_back(lane.tls_id);
    }
    tls_states_.resize(tls_ids_.size());
  }

  void add_ego() {
    const EgoSpec& ego = scenario_.ego;
    if (ego.existing) return;
    std::vector<std::string> edges = ego.route;
    if (edges.empty()) {
      const libsumo::TraCIStage stage = sumo_api::Simulation::findRoute(ego.from, ego.to, ego.vehicle_type);
      edges = stage.edges;
      if (edges.empty()) throw Error("scenario " + scenario_.name + ": ego: no route from edge `" + ego.from +
                                     "` to edge `" + ego.to + "`");
    }
    const std::string route_id = "bevsim_ego_route";
    sumo_api::Route::add(route_id, edges);
    sumo_api::Vehicle::add(ego.id, route_id, ego.vehicle_type, fmt(ego.depart_s), ego.depart_lane, "base",
                           ego.depart_speed);
  }

  void refresh_ego_presence() {
    const auto ids = sumo_api::Vehicle::getIDList();
    ego_present_ = std::find(ids.begin(), ids.end(), scenario_.ego.id) != ids.end();
  }

  void wait_for_ego() {
    const double limit = options_.ego_wait_limit_s + scenario_.ego.depart_s;
    refresh_ego_presence();
    while (!ego_present_) {
      if (sumo_api::Simulation::getTime() > limit)
        throw Error("scenario " + scenario_.name + " (" + scenario_.file + "): ego: vehicle `" + scenario_.ego.id +
                    "` did not enter the network within " + fmt(limit) + " s of SUMO time" +
                    (scenario_.sumo_args.empty() ? std::string()
                                                 : "; the scenario's sumo_args may keep it out (--scale, ...)"));
      sumo_api::Simulation::step();
      refresh_ego_presence();
    }
    ego_route_ = sumo_api::Vehicle::getRoute(scenario_.ego.id);
    const std::string& ego = scenario_.ego.id;
    ego_dynamics_ = {sumo_api::Vehicle::getAccel(ego), sumo_api::Vehicle::getDecel(ego),
                     sumo_api::Vehicle::getEmergencyDecel(ego), sumo_api::Vehicle::getLength(ego),
                     sumo_api::Vehicle::getMaxSpeed(ego),
                     sumo_api::VehicleType::getImperfection(sumo_api::Vehicle::getTypeID(ego))};
    if (options_.ego_mode == EgoMode::external) {
      sumo_api::Vehicle::setSpeedMode(scenario_.ego.id, 0);
      sumo_api::Vehicle::setLaneChangeMode(scenario_.ego.id, 0);
    }
  }

  Scenario scenario_;
  SumoOptions options_;
  RoadMap map_;
  std::vector<ControlledLane> controlled_;
  std::vector<std::string> ego_route_;
  VehicleDynamics ego_dynamics_;
  std::set<std::string> replayed_;
  mutable std::map<std::string, std::pair<double, double>> geometry_;
  mutable std::map<std::string, ActorKind> kinds_;
  mutable std::map<std::string, std::pair<double, double>> person_geometry_;  // persons' ids are their own
  mutable std::vector<KnownActor> known_vehicles_, known_persons_, known_scratch_;
  std::vector<std::string> tls_ids_;             // the traffic lights that control a lane
  std::vector<std::size_t> tls_of_lane_;         // per controlled_ lane: its index in tls_ids_
  mutable std::vector<std::string> tls_states_;  // per tls_ids_: the last state string read
  mutable std::vector<SignalState> signals_;     // what tls_states_ mean for controlled_
  long ticks_ = 0;
  bool ego_present_ = false;
};

}  // namespace bevsim::detail::BEVSIM_SUMO_BACKEND
