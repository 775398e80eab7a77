// bevsim render: BEV pictures of a scenario's expert run (SUMO drives the ego), as PNG frames
// and optionally an MP4.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>
#include <opencv2/videoio.hpp>

#include "sim/bev/rasterizer.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"
#include "sim/world/scenario.hpp"
#include "tools/command.hpp"
#include "tools/common.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {
namespace {

struct RenderArgs {
  std::string scenario;
  std::string out;
  int every = 1;          // ticks between rendered frames
  bool video = false;     // also write DIR/<scenario>.mp4
  int seed = -1;          // -1 = the scenario's own seed
  double duration_s = 0;  // 0 = the scenario's own duration
  int scale = 3;          // picture pixels per raster pixel
};

int render(const RenderArgs& args) {
  namespace fs = std::filesystem;
  const Scenario scenario = load_scenario(args.scenario);
  const int seed = args.seed >= 0 ? args.seed : scenario.seed;
  // Render replaces every frame_*.png of --out and <scenario>.mp4 there: none may be an input.
  {
    std::vector<NamedPath> inputs = {{"the scenario file", scenario.file}, {"the network", scenario.network}};
    for (const std::string& f : scenario.routes) inputs.push_back({"a routes file", f});
    for (const std::string& f : scenario.additional) inputs.push_back({"an additional file", f});
    std::error_code same;
    const fs::path out = fs::weakly_canonical(args.out, same);
    for (const NamedPath& input : inputs) {
      const fs::path in = fs::weakly_canonical(input.path, same);
      if (same || in.parent_path() != out) continue;
      const std::string name = in.filename().string();
      const bool frame = name.rfind("frame_", 0) == 0 && in.extension() == ".png";
      if (frame || name == scenario.name + ".mp4")
        throw Error("--out: " + args.out + ": render replaces its frame_*.png and " + scenario.name + ".mp4, and " +
                    input.what + " " + input.path + " is one of them; render into another folder");
    }
  }
  prepare_output_dir(args.out, "--out");
  std::error_code ec;
  // Frames and video are made in a scratch folder next to --out and replace an earlier render's
  // at the end: no frame of another run stays behind, and a killed render leaves the old one.
  const PartFolder part(args.out, "--out");
  const std::string& scratch = part.path();

  RunOptions options;
  check_duration_override(scenario, args.duration_s);
  options.duration_s = args.duration_s;
  const double duration_s = args.duration_s > 0 ? args.duration_s : scenario.duration_s;
  const double fps = 1.0 / (scenario.step_length_s * args.every);
  // MPEG-4 needs a frame rate it can express as a time base; below 0.1 fps encoders refuse it.
  if (args.video && fps < 0.1)
    throw Error("--every: " + std::to_string(args.every) + " ticks between frames makes a " + std::to_string(fps) +
                " fps video; with --video give at most " +
                std::to_string(static_cast<long>(10.0 / scenario.step_length_s)) + " ticks");

  const std::string video_path = path_inside(args.out, scenario.name + ".mp4");
  const std::string video_tmp = path_inside(scratch, scenario.name + ".mp4");
  std::unique_ptr<BevRasterizer> rasterizer;
  cv::VideoWriter writer;
  long tick = 0, written = 0;
  Bev bev;
  auto on_frame = [&](const Frame& frame, const RoadMap& map) {
    stop_point();
    if (!rasterizer) rasterizer = std::make_unique<BevRasterizer>(map);
    const long k = tick++;
    if (k % args.every != 0) return;
    rasterizer->full(frame, frame.ego.pose, bev);
    const cv::Mat rgb = to_rgb(bev, rasterizer->config(), args.scale);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", k);
    write_png((fs::path(scratch) / name).string(), rgb);
    if (args.video) {
      if (!writer.isOpened()) {
        writer.open(video_tmp, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, rgb.size());
        if (!writer.isOpened()) throw Error(video_path + ": cannot open an mp4v video writer");
      }
      writer.write(rgb);
    }
    ++written;
    std::fprintf(stderr, "\rrender: %s t=%.1f/%.1f s, %ld frames", scenario.name.c_str(), frame.t,
                 duration_s, written);
    std::fflush(stderr);
  };
  run_reference(scenario, seed, options, on_frame);
  std::fprintf(stderr, "\n");
  if (writer.isOpened()) writer.release();
  auto frames_in = [](const std::string& dir) {
    std::vector<fs::path> frames;
    std::error_code list;
    for (fs::directory_iterator it(dir, list), end; !list && it != end; it.increment(list))
      if (it->path().filename().string().rfind("frame_", 0) == 0 && it->path().extension() == ".png")
        frames.push_back(it->path());
    return frames;
  };
  {
    const HeldSignals held;
    for (const fs::path& old : frames_in(args.out))
      if (!ec) fs::remove(old, ec);
    for (const fs::path& made : frames_in(scratch))
      if (!ec) fs::rename(made, fs::path(args.out) / made.filename(), ec);
    if (!ec && args.video) fs::rename(video_tmp, video_path, ec);
    if (!ec && !args.video) fs::remove(video_path, ec);  // an earlier render's, of other frames
  }
  if (ec) throw Error(args.out + ": cannot move the frames into place: " + ec.message());
  std::fprintf(stderr, "render: wrote %ld PNG frames%s to %s\n", written,
               args.video ? (" and " + scenario.name + ".mp4").c_str() : "", args.out.c_str());
  return written > 0 ? 0 : 2;
}

// SIGINT, SIGTERM and SIGHUP stop at the next frame; the scratch folder goes, --out stays as it was.
int render_command(const RenderArgs& args) {
  return run_until_stopped("render", "--out keeps what an earlier render left there",
                           [&] { return render(args); });
}

const CommandRegistration registration(
    "render", "Render the BEV of a scenario's expert run as PNG frames (and an MP4 with --video)",
    [](CLI::App& app) {
      auto args = std::make_shared<RenderArgs>();
      app.add_option("scenario", args->scenario, "scenario YAML")
          ->required()
          ->check(existing_file());
      app.add_option("--out,-o", args->out, "output folder (made if missing; must be writable)")
          ->required();
      app.add_option("--every", args->every, "render every N-th tick")
          ->check(int_range(1, 1000000))
          ->capture_default_str();
      app.add_flag("--video", args->video, "also write DIR/<scenario>.mp4 (fourcc mp4v)");
      add_seed_option(app, args->seed, "SUMO seed (default: the scenario's)");
      add_duration_option(app, args->duration_s, "s of scenario clock (default: the scenario's)");
      app.add_option("--scale", args->scale, "picture pixels per raster pixel")
          ->check(int_range(1, 16))
          ->capture_default_str();
      return [args] { return render_command(*args); };
    });

}  // namespace
}  // namespace bevsim::tools
