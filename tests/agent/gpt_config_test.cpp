// GptConfig: presets, validation, YAML overrides with file:line errors, JSON round trip.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "agent/gpt.hpp"
#include "sim/world/error.hpp"

namespace bevsim::agent {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_gpt_config_yaml(yaml, "model.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GptConfig, PresetsAreValidAndAsDesigned) {
  for (const char* name : {"tiny", "small", "paper"}) {
    const GptConfig c = GptConfig::preset(name);
    EXPECT_FALSE(c.problem().has_value()) << name << ": " << *c.problem();
    EXPECT_EQ(c.preset_name, name);
  }
  const GptConfig tiny = GptConfig::preset("tiny");
  EXPECT_EQ(tiny.bev_size, 64);
  EXPECT_EQ(tiny.n_layer, 2);
  EXPECT_EQ(tiny.n_embd, 64);
  EXPECT_EQ(tiny.context_steps, 8);
  const GptConfig paper = GptConfig::preset("paper");
  EXPECT_EQ(paper.bev_size, 224);
  EXPECT_EQ(paper.n_layer, 6);
  EXPECT_EQ(paper.n_head, 16);
  EXPECT_EQ(paper.n_embd, 4096);
  EXPECT_EQ(paper.batch_size, 8);
  EXPECT_EQ(paper.context_steps, 60);
  EXPECT_DOUBLE_EQ(paper.dropout, 0.1);
  EXPECT_DOUBLE_EQ(paper.lr, 1e-5);
  EXPECT_DOUBLE_EQ(paper.weight_decay, 1e-5);
  EXPECT_DOUBLE_EQ(paper.adam_eps, 1e-4);
  EXPECT_DOUBLE_EQ(paper.alpha_deg, 60.0);
  EXPECT_EQ(paper.warmup_steps, 10000);
  EXPECT_THROW(GptConfig::preset("huge"), Error);
}

TEST(GptConfig, ValidateNamesTheField) {
  GptConfig c = GptConfig::preset("tiny");
  c.n_embd = 65;  // not a multiple of n_head = 2
  ASSERT_TRUE(c.problem().has_value());
  EXPECT_EQ(c.problem()->rfind("n_embd:", 0), 0u) << *c.problem();
  c = GptConfig::preset("tiny");
  c.bev_size = 60;  // not divisible by 4 * 2^2
  EXPECT_EQ(c.problem()->rfind("bev_size:", 0), 0u);
  EXPECT_THROW(c.validate(), Error);
}

TEST(GptConfig, YamlOverridesAPreset) {
  const GptConfig c = parse_gpt_config_yaml(
      "preset: tiny\n"
      "n_layer: 3\n"
      "cnn_channels: [8, 16, 16]\n"
      "motion_scale: [2, 2, 0.2, 5]\n"
      "lr: 1.0e-4\n"
      "seed: 7\n",
      "model.yaml");
  EXPECT_EQ(c.preset_name, "tiny");
  EXPECT_EQ(c.n_layer, 3);
  EXPECT_EQ(c.bev_size, 64);  // from the preset
  EXPECT_EQ(c.cnn_channels, (std::vector<int>{8, 16, 16}));
  EXPECT_DOUBLE_EQ(c.motion_scale[2], 0.2);
  EXPECT_DOUBLE_EQ(c.lr, 1e-4);
  EXPECT_EQ(c.seed, 7u);
  // No preset: small.
  EXPECT_EQ(parse_gpt_config_yaml("n_layer: 2\n", "m.yaml").bev_size, 224);
}

TEST(GptConfig, YamlErrorsGiveFileLineFieldWhy) {
  EXPECT_EQ(error_of("preset: tiny\nn_layers: 3\n"), "model.yaml:2: n_layers: unknown field");
  EXPECT_EQ(error_of("preset: tiny\n\nn_layer: three\n"),
            "model.yaml:3: n_layer: expected an integer, got 'three'");
  EXPECT_EQ(error_of("preset: tiny\nn_head: 3\n"),
            "model.yaml:1: n_embd: must be a positive multiple of n_head, at most 16384");
  // Widths no machine could hold are refused before libtorch tries to allocate them.
  EXPECT_EQ(error_of("preset: tiny\nmlp_hidden: 2000000000\n"), "model.yaml:2: mlp_hidden: must be in [1, 65536]");
  EXPECT_EQ(error_of("preset: tiny\ndropout: 1.5\n"), "model.yaml:2: dropout: must be in [0, 1)");
  EXPECT_EQ(error_of("preset: giant\n"),
            "model.yaml:1: preset: unknown preset 'giant' (expected tiny, small or paper)");
  EXPECT_EQ(error_of("motion_scale: [1, 2]\n"),
            "model.yaml:1: motion_scale: expected a list of 4 numbers (dx, dy, dyaw, speed)");
  EXPECT_EQ(error_of("- a\n- b\n"), "model.yaml:1: model config: expected a mapping");
  EXPECT_NE(error_of("n_layer: [1,\n").find("model.yaml:"), std::string::npos);
  EXPECT_THROW(load_gpt_config("/nonexistent/model.yaml"), Error);
}

TEST(GptConfig, RouteChannelInPresetsAndOldCheckpointsReadThree) {
  EXPECT_EQ(GptConfig::preset("tiny").input_channels(), 4);
  EXPECT_EQ(GptConfig::preset("small").input_channels(), 4);
  EXPECT_EQ(GptConfig::preset("paper").input_channels(), 3);  // the paper's layout
  const GptConfig small = GptConfig::preset("small");
  EXPECT_EQ(small.input_floats(), 4u * 224 * 224);
  EXPECT_EQ(small.bev_floats(), 3u * 224 * 224);  // the raster and the targets keep 3
  // A checkpoint written before the field existed reads the paper's three channels.
  nlohmann::json j = nlohmann::json::parse(gpt_config_to_json(small));
  j.erase("route_channel");
  const GptConfig old = gpt_config_from_json(j.dump(), "old.pt");
  EXPECT_EQ(old.route_channel, 0);
  EXPECT_EQ(old.input_channels(), 3);
  EXPECT_EQ(*old.architecture_mismatch(small), "route_channel: 0 vs 1");
  j["route_channel"] = 2;
  EXPECT_THROW(gpt_config_from_json(j.dump(), "bad.pt"), Error);
}

TEST(GptConfig, JsonRoundTripAndMismatch) {
  GptConfig c = GptConfig::preset("small");
  c.seed = 123;
  c.motion_scale = {1.5, 1.0, 0.25, 12.0};
  const GptConfig back = gpt_config_from_json(gpt_config_to_json(c), "ckpt");
  EXPECT_EQ(gpt_config_to_json(back), gpt_config_to_json(c));
  EXPECT_FALSE(back.architecture_mismatch(c).has_value());
  GptConfig other = c;
  other.lr = 1.0;  // training fields may differ
  EXPECT_FALSE(other.architecture_mismatch(c).has_value());
  other.cnn_channels.back() = 64;
  EXPECT_EQ(*other.architecture_mismatch(c), "cnn_channels: [16, 32, 64, 64] vs [16, 32, 64, 128]");
  EXPECT_THROW(gpt_config_from_json("{\"n_layer\": 2}", "ckpt"), Error);
  EXPECT_THROW(gpt_config_from_json("not json", "ckpt"), Error);
  // An integer field that does not fit an int, or is not an integer, is named for that (nlohmann
  // alone would squeeze 10^12 into 32 bits and the range check would then complain of "< 1").
  auto error_for = [&](const char* field, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(gpt_config_to_json(c));
    j[field] = value;
    try {
      gpt_config_from_json(j.dump(), "ckpt");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_for("batch_size", 1000000000000LL), "ckpt: config: batch_size: out of range for an integer: 1000000000000");
  EXPECT_EQ(error_for("n_head", -5000000000LL), "ckpt: config: n_head: out of range for an integer: -5000000000");
  EXPECT_EQ(error_for("warmup_steps", 2.5), "ckpt: config: warmup_steps: expected an integer, got 2.5");
  EXPECT_EQ(error_for("batch_size", 0), "ckpt: config: batch_size: must be >= 1");
}

}  // namespace
}  // namespace bevsim::agent
