// libFuzzer target: the driving-log reader (sim/log/log.hpp: LogReader, FrameCursor,
// summarize_log), which `logs info`, `train` and `eval-open` use on files a user names. Each
// input is written as a SQLite file; SQLite's own side files (-wal, -shm) are removed after it.
#include <cstdint>
#include <cstdio>

#include "sim/log/log.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bevsim::fuzz::expect_clean_errors;
  const std::string path = bevsim::fuzz::write_input("log.db", data, size);
  expect_clean_errors("LogReader", [&] {
    const bevsim::LogReader reader = bevsim::LogReader::open(path);
    (void)reader.bevsim_version();
    (void)reader.created_at();
    const std::vector<bevsim::SceneMeta> scenes = reader.scenes();
    (void)bevsim::summarize_log(reader);
    // A few scenes, a bounded number of frames each: whole-file reads are the benchmarks' job.
    for (std::size_t i = 0; i < scenes.size() && i < 4; ++i) {
      const bevsim::SceneMeta& meta = scenes[i];
      expect_clean_errors("LogReader::scene", [&] { (void)reader.scene(meta.id); });
      expect_clean_errors("FrameCursor", [&] {
        bevsim::FrameCursor cursor = reader.frames(meta.id);
        bevsim::Frame frame;
        for (int k = 0; k < 64 && cursor.next(frame); ++k) {
        }
      });
      expect_clean_errors("FrameCursor (offset)", [&] {
        bevsim::FrameCursor cursor = reader.frames(meta.id, meta.frame_count / 2, 8);
        bevsim::Frame frame;
        while (cursor.next(frame)) {
        }
      });
      if (meta.frame_count <= 64)
        expect_clean_errors("read_scene_frames", [&] { (void)reader.read_scene_frames(meta.id); });
    }
  });
  for (const char* suffix : {"-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
  return 0;
}
