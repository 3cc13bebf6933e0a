// `gotiga simulate --timeline run.svg|run.html`: one run drawn as a timeline
// (report/timeline.hpp). The SVG must be well-formed XML with one bar per
// program action of the run and one lane per platform process; the HTML
// embeds it and loads nothing; the file is written atomically and never over
// an input.

#include <gtest/gtest.h>

#include <pugixml.hpp>
#include <sstream>
#include <string>

#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

using gotiga::testing::run_gotiga;
using gotiga::testing::slurp;
using gotiga::testing::TempDir;

namespace {

const std::string carrier = std::string(GOTIGA_SOURCE_DIR) + "/examples/carrier-bot/";
const std::string carrier_inputs = "--program '" + carrier + "program.golog' --platform '" + carrier +
                                   "arm.xml' --constraints '" + carrier + "constraints.mtl'";

// The program actions of the run printed by --show: the timed word's
// positions with an action, an "e_" ending the bar its "s_" started.
std::size_t actions_of_shown_run(const std::string& out) {
  std::istringstream in(out.substr(out.find("timed word:")));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find(". t=");
    if (t == std::string::npos) continue;
    const auto space = line.find(' ', t + 4);
    if (space == std::string::npos || line[space + 1] == '{') continue;
    n += line.compare(space + 1, 2, "e_") == 0 ? 0 : 1;
  }
  return n;
}

std::size_t count(const pugi::xml_document& svg, const std::string& xpath) {
  return svg.select_nodes(xpath.c_str()).size();
}

}  // namespace

TEST(Timeline, SvgIsWellFormedWithOneBarPerActionAndOneLanePerPlatformProcess) {
  TempDir dir;
  const std::string svg_path = dir.file("run.svg");
  const std::string options = carrier_inputs + " --runs 3 --show 2";
  auto shown = run_gotiga("simulate " + options);
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  auto r = run_gotiga("simulate " + options + " --timeline '" + svg_path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, shown.out) << "the summary does not change";
  pugi::xml_document svg;
  const pugi::xml_parse_result parsed = svg.load_file(svg_path.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at offset " << parsed.offset;
  EXPECT_STREQ(svg.document_element().name(), "svg");
  const std::size_t actions = actions_of_shown_run(shown.out);
  EXPECT_EQ(actions, 2u) << "carrier-bot: goto, then pick\n" << shown.out;
  EXPECT_EQ(count(svg, "//g[@class='action']"), actions);
  EXPECT_EQ(count(svg, "//g[@class='lane']"), 1u);
  EXPECT_EQ(count(svg, "//g[@class='lane'][@data-name='Arm']"), 1u);
  EXPECT_EQ(count(svg, "//g[@class='constraint']"), 2u);
  // The run satisfies both constraints at its end.
  for (const auto& lane : svg.select_nodes("//g[@class='constraint']"))
    EXPECT_STREQ(lane.node().select_node("g[last()]/text").node().child_value(), "holds");
  EXPECT_EQ(dir.entries(), 1u) << "no temporary file left";
}

TEST(Timeline, WithoutShowTheFirstRunIsDrawnAndNotPrinted) {
  TempDir dir;
  const std::string path = dir.file("run.svg");
  auto plain = run_gotiga("simulate " + carrier_inputs + " --runs 2");
  auto r = run_gotiga("simulate " + carrier_inputs + " --runs 2 --timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, plain.out);
  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file(path.c_str()));
  EXPECT_NE(svg.child("svg").child_value("title"), std::string());
  EXPECT_NE(std::string(svg.child("svg").child_value("title")).find("run 1 "), std::string::npos);
}

TEST(Timeline, HtmlEmbedsTheSvgAndLoadsNothing) {
  TempDir dir;
  const std::string path = dir.file("run.html");
  auto r = run_gotiga("simulate " + carrier_inputs + " --runs 1 --timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(path);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u) << html;
  EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST(Timeline, ATigaModelHasOneLanePerProcessAndNoActions) {
  TempDir dir;
  const std::string path = dir.file("door.svg");
  auto r = run_gotiga("simulate '" + std::string(GOTIGA_SOURCE_DIR) +
                      "/examples/uppaal/robot-door.xml' --runs 1 " + "--timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file(path.c_str()));
  EXPECT_EQ(count(svg, "//g[@class='lane']"), 2u);  // Robot, Door
  EXPECT_EQ(count(svg, "//g[@class='action']"), 0u);
}

// The fastest strategy is played on the model with the time-optimal game's
// elapsed-time process added; that process is not the model's and gets no lane.
TEST(Timeline, TheFastestStrategyOfATigaModelDrawsOnlyTheModelsProcesses) {
  TempDir dir;
  const std::string path = dir.file("door.svg");
  auto r = run_gotiga("simulate '" + std::string(GOTIGA_SOURCE_DIR) +
                      "/examples/uppaal/robot-door.xml' --runs 1 --fastest --timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file(path.c_str()));
  EXPECT_EQ(count(svg, "//g[@class='lane']"), 2u);  // Robot, Door
  EXPECT_EQ(slurp(path).find("gotiga_Time"), std::string::npos);
}

TEST(Timeline, AnOutputThatIsAnInputOrNotSvgOrHtmlIsRefused) {
  TempDir dir;
  // A platform file named like a timeline: writing over it is refused before anything is read.
  const std::string platform = dir.write("arm.svg", slurp(carrier + "arm.xml"));
  auto same = run_gotiga("simulate --program '" + carrier + "program.golog' --platform '" + platform +
                         "' --constraints '" + carrier + "constraints.mtl' --timeline '" + platform + "'");
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_NE(same.err.find("--timeline"), std::string::npos) << same.err;
  EXPECT_EQ(slurp(platform), slurp(carrier + "arm.xml"));
  auto png = run_gotiga("simulate " + carrier_inputs + " --timeline '" + dir.file("run.png") + "'");
  EXPECT_EQ(png.exit_code, 2) << png.err;
  EXPECT_NE(png.err.find("FILE.svg or FILE.html"), std::string::npos) << png.err;
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(Timeline, TheCarrierBotReadmeShowsTheTimelineTheCommandDraws) {
  TempDir dir;
  const std::string path = dir.file("timeline.svg");
  auto r = run_gotiga("simulate " + carrier_inputs + " --runs 1 --timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path), slurp(carrier + "pictures/timeline.svg"))
      << "regenerate it with the command in examples/carrier-bot/README.md";
}

TEST(Timeline, ALostGameDrawsACounterPlayWhereAConstraintFails) {
  TempDir dir;
  const std::string path = dir.file("lost.svg");
  const std::string examples = std::string(GOTIGA_SOURCE_DIR) + "/examples/";
  auto r = run_gotiga("simulate --program '" + carrier + "program.golog' --platform '" + examples +
                      "carrier-bot-slow-arm/arm.xml' --platform '" + examples +
                      "carrier-bot-deadline/watchdog.xml' --constraints '" + examples +
                      "carrier-bot-deadline/constraints.mtl' --runs 1 --timeline '" + path + "'");
  ASSERT_EQ(r.exit_code, 1) << r.err << r.out;
  pugi::xml_document svg;
  ASSERT_TRUE(svg.load_file(path.c_str()));
  EXPECT_EQ(count(svg, "//g[@class='lane']"), 2u);  // Arm, Watchdog
  EXPECT_EQ(count(svg, "//g[@class='constraint']"), 3u);
  // The counter-play ends with a violated constraint (the game is lost).
  std::size_t failing = 0;
  for (const auto& lane : svg.select_nodes("//g[@class='constraint']"))
    failing += std::string(lane.node().select_node("g[last()]/text").node().child_value()) == "fails";
  EXPECT_GE(failing, 1u);
}
