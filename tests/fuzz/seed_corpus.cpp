// Writes seed inputs for the fuzz targets into a folder each: frame lines
// (both dialects), client-command-like expressions, delimited streams,
// serial link streams, settings, and small model files of every kind that
// model_files_fuzz reads (its reader's byte first; support/small_models,
// so that the seeds are small).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"
#include "link_protocol.h"
#include "support/random_frame.hpp"
#include "support/small_models.hpp"
#include "calibration/model.hpp"
#include "freespace/floor_model.hpp"
#include "vision/haar/cascade_xml.hpp"

namespace fs = std::filesystem;

static void put(const fs::path& dir, int i, const std::string& bytes) {
  std::ofstream(dir / ("seed" + std::to_string(i)), std::ios::binary) << bytes;
}

// model_files_fuzz's seeds: each reader's byte, then a model file's text.
static void model_seeds(const fs::path& dir) {
  using namespace percept::testing;
  const auto seed = [&](int reader, const std::string& name, auto save) {
    put(dir, reader, std::string(1, static_cast<char>(reader)) + saved_text(name, save));
  };
  seed(0, "cascade.xml", [](const std::string& p) { percept::vision::write_cascade_xml(small_cascade(), p); });
  seed(1, "svm.yml", [](const std::string& p) { small_svm_stage().save(p); });
  seed(2, "team.yml", [](const std::string& p) { small_team_classifier().save(p); });
  seed(3, "colour.yml", [](const std::string& p) { small_colour_classifier().save(p); });
}

// calibration_files_fuzz's seeds: placements CSVs (byte 0) and a model
// trained on a few of them (byte 1), as text.
static void calibration_seeds(const fs::path& dir) {
  using namespace percept::calibration;
  const std::string csv =
      "tilt_deg,pan_deg,angle_deg,dist_cm,centroid_x_px,centroid_y_px,box_x_px,box_y_px,box_w_px,box_h_px,image\n"
      "35,0,-8.00,40.00,402.1,300.5,390,288,24,25,evaluation/a.png\n"
      "35,0,0.00,45.00,319.6,280.2,309,270,21,21,\n";
  put(dir, 0, std::string(1, '\0') + csv);
  Samples angle, dist, hybrid;
  for (int i = 0; i < 12; ++i) {
    const double x = 100 + 30 * i, h = 10 + i;
    angle.x.push_back({x, 200 + 5.0 * i, 35});
    angle.y.push_back(20 - x / 16);
    dist.x.push_back({h});
    dist.y.push_back(600 / h);
    hybrid.x.push_back({x, 200 + 5.0 * i, h, 35});
    hybrid.y.push_back(0.01 * i);
  }
  CalibrationModel m;
  m.svr_angle = Svr::train(angle, {});
  m.svr_dist = Svr::train(dist, {});
  m.hybrid_angle = Svr::train(hybrid, {});
  m.hybrid_dist = Svr::train(hybrid, {});
  put(dir, 1, std::string(1, '\1') + m.text());
}

// The fusion fuzzer's input: a selector byte, then doubles and flag bytes
// (one evaluation: camera, IR, rule distance; a frame: objects, IR ranges).
void fusion_seeds(const fs::path& dir) {
  const auto bytes = [](std::initializer_list<double> values, char selector) {
    std::string s(1, selector);
    for (double v : values) {
      s.append(reinterpret_cast<const char*>(&v), sizeof v);
      s.push_back(1);
    }
    return s;
  };
  put(dir, 0, bytes({12, 11, 30, 15, 30}, 0));
  put(dir, 1, bytes({-5, 50, 0, 48, 48}, 0));
  put(dir, 2, bytes({2, 42, 31, 14, 70, 20, 9}, 3));
}

// floor_templates_fuzz's seeds: small floor models, with and without lines.
static void floor_seeds(const fs::path& dir) {
  using namespace percept::freespace;
  for (int k = 0; k < 3; ++k) {
    FloorModel m;
    m.rows = 2 + k;
    m.cols = 3;
    m.image = {12 * (k + 1), 8 * (k + 1)};
    FloorBank b;
    b.tilt_deg = 20 + 10 * k;
    b.spread = 0.2f;
    if (k > 0) b.paint = {2.5f, 1.4f, 2.3f};
    b.paint_cut = 30;
    const cv::Size cell(m.image.width / m.cols, m.image.height / m.rows);
    for (int r = 0; r < m.rows; ++r) b.templates.push_back(r == 0 ? cv::Mat() : cv::Mat(cell, CV_8UC3, cv::Scalar(50, 130, 55)));
    b.expected_sad = cv::Mat(m.rows, m.cols, CV_32F, cv::Scalar(100));
    b.colour = cv::Mat(m.rows, m.cols, CV_32FC3, cv::Scalar(50, 130, 55));
    b.cut = cv::Mat(m.rows, m.cols, CV_32F, cv::Scalar(20));
    m.banks.push_back(b);
    put(dir, k, write_floor_model(m));
  }
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seed_corpus DIR   (writes DIR/sexp, DIR/frame_text, DIR/delimited, DIR/link,\n"
                 "                              DIR/settings, DIR/model_files)\n";
    return 2;
  }
  const fs::path root = argv[1];
  for (const char* sub : {"sexp", "frame_text", "delimited", "link", "settings", "model_files", "commands", "calibration", "fusion", "floor"}) {
    fs::create_directories(root / sub);
  }
  model_seeds(root / "model_files");
  calibration_seeds(root / "calibration");
  floor_seeds(root / "floor");
  using percept::frame_text::Dialect;
  for (int i = 0; i < 12; ++i) {
    percept::testing::RandomFrameOptions opt;
    opt.objects = i % 4;
    const auto frame = percept::testing::random_frame(static_cast<std::uint64_t>(i), opt);
    const auto text = percept::frame_text::write(frame, {i % 2 ? Dialect::kLiteral : Dialect::kGrouped, i % 3 != 0});
    put(root / "frame_text", i, text);
    put(root / "sexp", i, text.substr(0, 4000));
    percept::v1::ServerMessage msg;
    *msg.mutable_frame() = frame;
    put(root / "delimited", i, std::string(1, static_cast<char>(i * 7)) + percept::delimited::encode(msg));
  }
  // Serial link streams: every message type, back to back.
  {
    std::string stream;
    std::uint8_t wire[PL_MAX_WIRE];
    const pl_sensors s{123456u, {1, 2, 3, 4, 5}, 1500, 1500, 0};
    const pl_status st{1u, 2, 3, 4, 5, 6, 7, 8, 9, 1};
    const pl_config c{50, 10, 500, 0, 900, 2100, 1500, 100, 0, 0};
    const pl_hello h{1, 0, 1, 0, 1};
    const pl_pong p{1u, 2u};
    const pl_ping pg{3u};
    const pl_set_head sh{100, -100};
    const pl_ack a{PL_CONFIG, 1, 0};
    const auto add = [&](std::size_t n) { stream.append(reinterpret_cast<const char*>(wire), n); };
    add(pl_encode_sensors(&s, 1, wire));
    add(pl_encode_status(&st, 2, wire));
    add(pl_encode_config(&c, 3, wire));
    add(pl_encode_hello(&h, 4, wire));
    add(pl_encode_pong(&p, 5, wire));
    add(pl_encode_ping(&pg, 6, wire));
    add(pl_encode_set_head(&sh, 7, wire));
    add(pl_encode_ack(&a, 8, wire));
    add(pl_encode_nack(&a, 9, wire));
    add(pl_encode_heartbeat(10, wire));
    put(root / "link", 0, stream);
    put(root / "link", 1, std::string("\x05garbage\x00") + stream);
  }
  put(root / "settings", 0, "a:\n  flag: true\n  b:\n    i64: -5\nu32: 7\nd: 1.5\ns: text\nc: b\n");
  put(root / "settings", 1, "{a: {flag: no}, u32: [1, 2], ? [x] : y}\n");
  const char* commands[] = {"(subscribe (format sexp) (transport tcp))", "(head 10.5 -20)", "(ping)",
                            "(error too_deep \"x\")", "(a \"esc\\\"aped\" ; comment\n b)"};
  int i = 100;
  for (const char* c : commands) put(root / "sexp", i++, c);
  // perceptd's commands: '\0' + a text line, '\1' + length-prefixed ClientCommands.
  const char* lines[] = {"(subscribe (format literal) (kinds ball goal) (free_space on) (rate 10) (paper on))",
                         "(subscribe (format proto) (udp 127.0.0.1 6000))", "(unsubscribe)",
                         "(head 10.5 -20 \"token\")", "(ping 7 123456)"};
  i = 0;
  for (const char* l : lines) put(root / "commands", i++, std::string(1, '\0') + l);
  std::string stream(1, '\1');
  percept::v1::ClientCommand c;
  c.mutable_subscribe()->set_format(percept::v1::PROTOBUF);
  c.mutable_subscribe()->add_kinds(percept::v1::BALL);
  c.mutable_subscribe()->set_max_rate_hz(15);
  percept::delimited::append(c, stream);
  c.mutable_head()->set_pan_deg(12);
  c.mutable_head()->set_token("t");
  percept::delimited::append(c, stream);
  c.mutable_ping()->set_nonce(3);
  percept::delimited::append(c, stream);
  put(root / "commands", i++, stream);
  fusion_seeds(root / "fusion");
  return 0;
}
