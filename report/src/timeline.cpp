#include "gotiga/report/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "gotiga/mtl2ta/evaluator.hpp"
#include "gotiga/solver/game/time_optimal.hpp"

namespace gotiga::report {
namespace {

namespace game = solver::game;
using game::Rational;

double value(const Rational& r) {
  return static_cast<double>(r.num) / static_cast<double>(r.den);
}

Rational rational(const mtl2ta::Time& t) {
  return Rational::of(t.numerator(), t.denominator());
}

// Appends `label` from `start` to a lane, extending the last span if it has the same label.
void extend(TimelineLane& lane, const std::string& label, const Rational& start) {
  if (!lane.spans.empty() && lane.spans.back().label == label) return;
  if (!lane.spans.empty()) lane.spans.back().end = start;
  lane.spans.push_back({label, start, start, false});
}

void close_lanes(std::vector<TimelineLane>& lanes, const Rational& end) {
  for (auto& lane : lanes)
    if (!lane.spans.empty()) lane.spans.back().end = end;
}

// Program actions from the timed word: "s_goto(m1,m2)" opens a bar that the
// next "e_goto(m1,m2)" closes; any other action is a bar of one instant.
std::vector<TimelineSpan> action_bars(const mtl2ta::TimedWord& word, const Rational& end) {
  std::vector<TimelineSpan> bars;
  for (const auto& position : word) {
    const std::string& a = position.action;
    if (a.empty()) continue;
    const Rational at = rational(position.time);
    if (a.rfind("e_", 0) == 0) {
      const std::string name = a.substr(2);
      const auto open = std::find_if(bars.begin(), bars.end(),
                                     [&](const TimelineSpan& b) { return b.open && b.label == name; });
      if (open != bars.end()) {
        open->end = at;
        open->open = false;
        continue;
      }
    }
    const bool starts = a.rfind("s_", 0) == 0;
    bars.push_back({starts ? a.substr(2) : a, at, at, starts});
  }
  for (auto& b : bars)
    if (b.open) b.end = end;
  return bars;
}

// Per constraint: does the word up to each position satisfy it?
std::vector<TimelineLane> constraint_lanes(const synthesis::Game& g, const mtl2ta::TimedWord& word,
                                           const Rational& end) {
  std::vector<TimelineLane> lanes;
  for (const auto& c : g.constraints()) {
    TimelineLane lane{c.name, {}};
    for (std::size_t k = 0; k < word.size(); ++k) {
      const mtl2ta::TimedWord prefix(word.begin(), word.begin() + static_cast<long>(k) + 1);
      extend(lane, mtl2ta::holds(*c.formula, prefix) ? "holds" : "fails", rational(word[k].time));
    }
    lanes.push_back(std::move(lane));
  }
  close_lanes(lanes, end);
  return lanes;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", x);
  return buffer;
}

std::string tick_label(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", t);
  return buffer;
}

// A tick spacing of 1, 2, 5, 10, 20, 50, ... giving at most 12 ticks.
double tick_step(double end) {
  static constexpr double factors[] = {2, 2.5, 2};
  double step = 1;
  for (std::size_t k = 0; end / step > 12; ++k) step *= factors[k % 3];
  return step;
}

constexpr double label_width = 190, plot_width = 760, row_height = 22, bar_height = 16;

}  // namespace

Timeline run_timeline(solver::ZoneGraph& graph, const game::PlayedRun& run, const synthesis::Game* g,
                      const synthesis::RunCheck* check, const std::string& title) {
  const auto& system = graph.system();
  Timeline timeline;
  timeline.title = title;
  timeline.end = run.end_time;
  // The platform processes (all processes of a TIGA model), not the program,
  // the observers or the time-optimal game's elapsed-time process.
  std::vector<std::size_t> shown;
  for (std::size_t p = 0; p < system.processes.size(); ++p) {
    const auto t = static_cast<std::size_t>(system.processes[p].template_index);
    if (g ? t < g->template_origins().size() &&
                g->template_origins()[t] == synthesis::TemplateOrigin::platform
          : system.processes[p].name != game::elapsed_time_process)
      shown.push_back(p);
  }
  for (std::size_t p : shown) timeline.locations.push_back({system.processes[p].name, {}});
  auto visit = [&](solver::DiscreteId state, const Rational& at) {
    const auto locations = graph.store().locations(state);
    for (std::size_t k = 0; k < shown.size(); ++k) {
      const auto& process = system.processes[shown[k]];
      extend(timeline.locations[k], process.locations[static_cast<std::size_t>(locations[shown[k]])].name,
             at);
    }
  };
  visit(run.initial, Rational{});
  for (const auto& step : run.steps) visit(step.target, step.time);
  close_lanes(timeline.locations, run.end_time);
  if (check) {
    timeline.actions = action_bars(check->word, run.end_time);
    if (g) timeline.constraints = constraint_lanes(*g, check->word, run.end_time);
  }
  return timeline;
}

std::string timeline_svg(const Timeline& timeline) {
  const double end = std::max(value(timeline.end), 1.0);
  const double scale = plot_width / end;
  auto x = [&](const Rational& t) { return label_width + value(t) * scale; };
  // Actions that overlap in time go to different rows.
  std::vector<std::size_t> action_row;
  std::vector<double> row_end;
  for (const auto& a : timeline.actions) {
    std::size_t r = 0;
    while (r < row_end.size() && row_end[r] > value(a.start)) ++r;
    if (r == row_end.size()) row_end.push_back(0);
    // A bar of one instant still takes a little room, so the next one does not hide it.
    row_end[r] = std::max(value(a.end), value(a.start) + 8 / scale);
    action_row.push_back(r);
  }
  const std::size_t action_rows = std::max<std::size_t>(row_end.size(), timeline.actions.empty() ? 0 : 1);
  const double top = 40;
  const double actions_top = top + (action_rows ? row_height : 0);
  const double lanes_top = actions_top + static_cast<double>(action_rows) * row_height +
                           (timeline.locations.empty() ? 0 : row_height);
  const double constraints_top = lanes_top + static_cast<double>(timeline.locations.size()) * row_height +
                                 (timeline.constraints.empty() ? 0 : row_height);
  const double axis_y = constraints_top + static_cast<double>(timeline.constraints.size()) * row_height + 8;
  const double height = axis_y + 40;
  const double width = label_width + plot_width + 30;

  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(width) << "\" height=\""
      << number(height) << "\" viewBox=\"0 0 " << number(width) << " " << number(height)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out << "<title>" << escaped(timeline.title) << "</title>\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << number(width) << "\" height=\"" << number(height)
      << "\" fill=\"white\"/>\n";
  out << "<text x=\"10\" y=\"22\" font-size=\"14\" font-weight=\"bold\">" << escaped(timeline.title)
      << "</text>\n";
  // Grid lines and the time axis.
  const double step = tick_step(end);
  out << "<g class=\"axis\">\n";
  for (double t = 0; t <= end + 1e-9; t += step) {
    const double px = label_width + t * scale;
    out << "<line x1=\"" << number(px) << "\" y1=\"" << number(top) << "\" x2=\"" << number(px) << "\" y2=\""
        << number(axis_y) << "\" stroke=\"#ddd\"/>\n";
    out << "<text x=\"" << number(px) << "\" y=\"" << number(axis_y + 16) << "\" text-anchor=\"middle\">"
        << tick_label(t) << "</text>\n";
  }
  out << "<line x1=\"" << number(label_width) << "\" y1=\"" << number(axis_y) << "\" x2=\""
      << number(label_width + plot_width) << "\" y2=\"" << number(axis_y) << "\" stroke=\"black\"/>\n";
  out << "<text x=\"" << number(label_width + plot_width / 2) << "\" y=\"" << number(axis_y + 32)
      << "\" text-anchor=\"middle\">time (model time units); the run ends at t = " << timeline.end.to_string()
      << "</text>\n</g>\n";

  auto heading = [&](double y, const std::string& text) {
    out << "<text x=\"10\" y=\"" << number(y - 6) << "\" font-weight=\"bold\">" << escaped(text)
        << "</text>\n";
  };
  auto span = [&](const std::string& cls, const TimelineSpan& s, double y, const std::string& fill,
                  const std::string& tooltip) {
    const double x0 = x(s.start);
    const double w = std::max(x(s.end) - x0, 2.0);
    out << "<g class=\"" << cls << "\"><title>" << escaped(tooltip) << "</title><rect x=\"" << number(x0)
        << "\" y=\"" << number(y + (row_height - bar_height) / 2) << "\" width=\"" << number(w)
        << "\" height=\"" << number(bar_height) << "\" fill=\"" << fill << "\" stroke=\"#333\"/>";
    out << "<text x=\"" << number(x0 + 3) << "\" y=\"" << number(y + row_height / 2 + 4) << "\">"
        << escaped(s.label) << "</text></g>\n";
  };

  if (!timeline.actions.empty()) {
    heading(actions_top, "program actions");
    out << "<g class=\"actions\">\n";
    for (std::size_t k = 0; k < timeline.actions.size(); ++k) {
      const TimelineSpan& a = timeline.actions[k];
      span("action", a, actions_top + static_cast<double>(action_row[k]) * row_height, "#9ecae1",
           a.label + ": " + a.start.to_string() + " to " + (a.open ? "(still running) " : "") +
               a.end.to_string());
    }
    out << "</g>\n";
  }
  auto lanes = [&](const std::vector<TimelineLane>& list, double lanes_y, const std::string& cls,
                   const std::string& title, bool status) {
    if (list.empty()) return;
    heading(lanes_y, title);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const double y = lanes_y + static_cast<double>(k) * row_height;
      out << "<g class=\"" << cls << "\" data-name=\"" << escaped(list[k].name) << "\">\n";
      out << "<text x=\"18\" y=\"" << number(y + row_height / 2 + 4) << "\">" << escaped(list[k].name)
          << "</text>\n";
      for (const auto& s : list[k].spans) {
        const std::string fill = !status              ? (k % 2 ? "#fdd0a2" : "#c7e9c0")
                                 : s.label == "holds" ? "#a1d99b"
                                                      : "#fc9272";
        span("span", s, y, fill,
             list[k].name + ": " + s.label + " from " + s.start.to_string() + " to " + s.end.to_string());
      }
      out << "</g>\n";
    }
  };
  lanes(timeline.locations, lanes_top, "lane", "locations", false);
  lanes(timeline.constraints, constraints_top, "constraint", "constraints (on the run so far)", true);
  out << "</svg>\n";
  return out.str();
}

std::string timeline_html(const Timeline& timeline) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << escaped(timeline.title)
      << "</title>\n<style>body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
         "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}</style>\n</head>\n<body>\n";
  out << timeline_svg(timeline);
  if (!timeline.actions.empty()) {
    out << "<h2>Program actions</h2>\n<table>\n<tr><th>action</th><th>start</th><th>end</th></tr>\n";
    for (const auto& a : timeline.actions)
      out << "<tr><td>" << escaped(a.label) << "</td><td>" << a.start.to_string() << "</td><td>"
          << (a.open ? "still running at " : "") << a.end.to_string() << "</td></tr>\n";
    out << "</table>\n";
  }
  out << "<h2>Locations</h2>\n<table>\n<tr><th>process</th><th>location</th><th>from</th><th>to</th></tr>\n";
  for (const auto& lane : timeline.locations)
    for (const auto& s : lane.spans)
      out << "<tr><td>" << escaped(lane.name) << "</td><td>" << escaped(s.label) << "</td><td>"
          << s.start.to_string() << "</td><td>" << s.end.to_string() << "</td></tr>\n";
  out << "</table>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace gotiga::report
