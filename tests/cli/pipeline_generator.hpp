#pragma once
// Random synthesis problems for the end-to-end differential test of the
// whole pipeline (pipeline_differential_test.cpp): a finite-domain Golog
// program (sequences, choose, pick, tests, if, bounded while loops,
// concurrent, durative and instant actions with durations), a random platform
// (one or two UPPAAL templates with controllable and uncontrollable edges,
// invariants, urgent and committed locations, a binary synchronisation,
// platform booleans and a global clock) and random MTL constraints over the
// whole supported fragment (mtl2ta's formula generator, its atoms p, q, r
// replaced by fluents, Perf(..), occ(..), platform booleans, location atoms
// and clock atoms, global or local to the platform's template).

#include <random>
#include <regex>
#include <string>
#include <vector>

#include "mtl2ta/formula_generator.hpp"

namespace gotiga::testing {

struct PipelineInstance {
  std::string program;      // .golog
  std::string platform;     // UPPAAL XML
  std::string constraints;  // .mtl
};

struct PipelineOptions {
  // `{gc > 2}`, `{R.x > 2}` atoms over the platform's global clock and R's local one
  bool clock_atoms = true;
};

class PipelineGenerator {
 public:
  explicit PipelineGenerator(unsigned seed, PipelineOptions options = {})
      : rng_(seed), formulas_(seed * 7919u + 1u), options_(options) {}

  PipelineInstance next() {
    objects_ = pick(2) ? std::vector<std::string>{"a", "b"} : std::vector<std::string>{"a"};
    PipelineInstance i;
    i.program = program();
    i.platform = platform();
    i.constraints = constraints();
    return i;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string object() { return objects_[static_cast<std::size_t>(pick(static_cast<int>(objects_.size())))]; }

  // ---- the program -------------------------------------------------------
  std::string state_formula(const std::string& o) {
    switch (pick(7)) {
      case 0:
        return "Ready";
      case 1:
        return "!Busy";
      case 2:
        return "!Done(" + o + ")";
      case 3:
        return "Done(" + o + ")";
      case 4:
        return "(Ready | Done(" + o + "))";
      case 5:
        return "!Ready";
      default:
        return "true";
    }
  }

  std::string program() {
    const int work_lo = pick(2), work_hi = work_lo + 1 + pick(3);
    const int move_lo = pick(3), move_hi = move_lo + pick(3);
    std::string p;
    p += "symbol domain Obj = { " + std::string(objects_.size() == 2 ? "a, b" : "a") + " }\n";
    p += "bool fluent Done(Obj o) {\ninitially:\n    (o) = false;\n}\n";
    p +=
        std::string("bool fluent Ready() {\ninitially:\n    () = ") + (pick(2) ? "true" : "false") + ";\n}\n";
    p += "bool fluent Busy() {\ninitially:\n    () = false;\n}\n";
    p += "action work(Obj o) {\n";
    // Rarely unbounded: the environment may then hold the action forever.
    if (pick(12) != 0) p += "duration: [" + std::to_string(work_lo) + ", " + std::to_string(work_hi) + "]\n";
    p += "precondition:\n    " + std::string(pick(2) ? "!Done(o)" : "true") + "\n";
    const bool busy = pick(2);
    if (busy) p += "start_effect:\n    Busy() = true;\n";
    p += "effect:\n    Done(o) = true;\n";
    if (busy) p += "    Busy() = false;\n";
    p += "}\n";
    p += "action move() {\nduration: [" + std::to_string(move_lo) + ", " + std::to_string(move_hi) + "]\n";
    p += "precondition:\n    " + std::string(pick(2) ? "!Busy" : "true") + "\n";
    p += std::string("effect:\n    Ready() = ") + (pick(2) ? "false" : "true") + ";\n}\n";
    p += "instant action prep() {\nprecondition:\n    " + std::string(pick(2) ? "!Ready" : "true") +
         "\neffect:\n    Ready() = true;\n}\n";
    p += "procedure main() " + block(2) + "\n";
    return p;
  }

  std::string simple_statement() {
    const std::string o = object();
    switch (pick(5)) {
      case 0:
        return "work(" + o + ");";
      case 1:
        return "start(work(" + o + ")); end(work(" + o + "));";
      case 2:
        return "move();";
      case 3:
        return "prep();";
      default:
        return "test(" + state_formula(o) + ");";
    }
  }

  std::string statement(int depth) {
    if (depth == 0) return simple_statement();
    const std::string o = object();
    switch (pick(9)) {
      case 0:
        return "choose { " + block(depth - 1) + " " + block(depth - 1) + " }";
      case 1:
        return "pick (Obj x) { work(x); }";
      case 2:
        return "if (" + state_formula(o) + ") " + block(depth - 1) + " else " + block(depth - 1);
      case 3:
        // Bounded: work(o) makes Done(o) true, so one iteration ends the loop.
        return "while (!Done(" + o + ")) { work(" + o + "); }";
      case 4:
        return "concurrent { { move(); } { prep(); } }";
      default:
        return simple_statement();
    }
  }

  std::string block(int depth) {
    std::string b = "{";
    const int n = 1 + pick(3);
    for (int k = 0; k < n; ++k) {
      b += ' ';
      b += statement(depth);
    }
    return b + " }";
  }

  // ---- the platform ------------------------------------------------------
  std::string clock_guard(const std::string& clock) {
    static const char* ops[] = {">=", ">", "<=", "<", "=="};
    return clock + " " + ops[pick(5)] + " " + std::to_string(pick(4));
  }

  std::string platform() {
    locations_ = 2 + pick(3);
    two_templates_ = pick(3) == 0;
    std::string x = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<nta>\n<declaration>";
    x += "bool busy = false;\nbool ok = false;\nclock gc;";
    if (two_templates_) x += "\nchan sig;";
    x += "</declaration>\n";
    x += "<template><name>R</name><declaration>clock x;</declaration>\n";
    std::vector<std::string> kinds(static_cast<std::size_t>(locations_));
    for (int l = 0; l < locations_; ++l) {
      x += "<location id=\"r" + std::to_string(l) + "\"><name>r" + std::to_string(l) + "</name>";
      if (pick(3) == 0) x += "<label kind=\"invariant\">x &lt;= " + std::to_string(1 + pick(4)) + "</label>";
      x += "</location>\n";
    }
    // Urgent or committed (never the initial location, so time can pass at 0).
    if (locations_ > 2 && pick(4) == 0) {
      const int l = 1 + pick(locations_ - 1);
      const std::string tag = pick(2) ? "<urgent/>" : "<committed/>";
      const std::string id = "<location id=\"r" + std::to_string(l) + "\">";
      const auto at = x.find(id);
      const auto close = x.find("</location>", at);
      x.insert(close, tag);
    }
    x += "<init ref=\"r0\"/>\n";
    // A location with an invariant, urgency or commitment has a way out, so
    // the platform rarely stops time on its own.
    for (int l = 0; l < locations_; ++l) {
      const std::string id = "<location id=\"r" + std::to_string(l) + "\">";
      const auto at = x.find(id);
      const auto close = x.find("</location>", at);
      const std::string body = x.substr(at, close - at);
      if (body.find("invariant") != std::string::npos || body.find("<urgent/>") != std::string::npos ||
          body.find("<committed/>") != std::string::npos)
        exits_.push_back(l);
    }
    for (int l : exits_)
      x += "<transition" + std::string(pick(2) ? " controllable=\"false\"" : "") + "><source ref=\"r" +
           std::to_string(l) +
           "\"/><target ref=\"r0\"/><label kind=\"assignment\">x = 0</label></transition>\n";
    exits_.clear();
    const int edges = locations_ + pick(locations_ + 1);
    bool sent = false;
    for (int e = 0; e < edges; ++e) {
      const int s = pick(locations_), t = pick(locations_);
      std::string labels;
      if (pick(3) != 0)
        labels += "<label kind=\"guard\">" + xml_escape(clock_guard(pick(4) ? "x" : "gc")) + "</label>";
      if (two_templates_ && !sent && pick(3) == 0) {
        labels += "<label kind=\"synchronisation\">sig!</label>";
        sent = true;
      }
      std::string update;
      switch (pick(5)) {
        case 0:
          update = "x = 0";
          break;
        case 1:
          update = "busy = true";
          break;
        case 2:
          update = "busy = false, x = 0";
          break;
        case 3:
          update = "ok = !ok";
          break;
        default:
          break;
      }
      if (!update.empty()) labels += "<label kind=\"assignment\">" + update + "</label>";
      x += "<transition" + std::string(pick(2) ? " controllable=\"false\"" : "") + "><source ref=\"r" +
           std::to_string(s) + "\"/><target ref=\"r" + std::to_string(t) + "\"/>" + labels +
           "</transition>\n";
    }
    x += "</template>\n";
    std::string system = "system R;";
    if (two_templates_) {
      // A lamp that receives sig and may be switched back by the environment.
      x += "<template><name>Lamp</name>\n<location id=\"off\"><name>off</name></location>\n"
           "<location id=\"on\"><name>on</name></location>\n<init ref=\"off\"/>\n"
           "<transition><source ref=\"off\"/><target ref=\"on\"/>"
           "<label kind=\"synchronisation\">sig?</label><label kind=\"assignment\">ok = "
           "true</label></transition>\n"
           "<transition controllable=\"false\"><source ref=\"on\"/><target ref=\"off\"/>"
           "<label kind=\"guard\">gc &gt;= 1</label></transition>\n</template>\n";
      system = "system R, Lamp;";
    }
    x += "<system>" + system + "</system>\n</nta>\n";
    return x;
  }

  static std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '<')
        out += "&lt;";
      else if (c == '>')
        out += "&gt;";
      else if (c == '&')
        out += "&amp;";
      else
        out += c;
    }
    return out;
  }

  // ---- the constraints ---------------------------------------------------
  std::string atom() {
    const std::string o = object();
    const int kinds = options_.clock_atoms ? 12 : 11;
    switch (pick(kinds)) {
      case 0:
        return "Done(" + o + ")";
      case 1:
        return "Ready";
      case 2:
        return "Busy";
      case 3:
        return "busy";
      case 4:
        return "ok";
      case 5:
        return "{R.r" + std::to_string(pick(locations_)) + "}";
      case 6:
        return "occ(s_work(" + o + "))";
      case 7:
        return "occ(e_work(" + o + "))";
      case 8:
        return "occ(prep)";
      case 9:
        return "Perf(work(" + o + "))";
      case 10:
        return two_templates_ ? "{Lamp.on}" : "Perf(move)";
      default:
        // The global clock, or R's own clock x (a template-local atom).
        return std::string(pick(2) ? "{gc > " : "{R.x > ") + std::to_string(pick(4)) + "}";
    }
  }

  std::string typical() {
    const std::string c = std::to_string(pick(4));
    switch (pick(12)) {
      case 0:
        return "G (p -> O[0," + c + "] q)";
      case 1:
        return "G (p -> F[0," + std::to_string(2 + pick(4)) + "] q)";
      case 2:
        return "G !(p & q)";
      case 3:
        return "G (p -> !F[0," + c + "] q)";
      case 4:
        return "G (p -> (q S r))";
      case 5:
        return "G (p -> Y q)";
      case 6:
        return "G (p -> G[0," + c + "] !q)";
      // Windows that exclude 0: bounded-obligation observers (K slots), whose
      // overflow counts as a violation; a loss they may cause is undecided.
      case 7:
        return "G (p -> F[1," + std::to_string(1 + pick(4)) + "] q)";
      case 8:
        return "G (p -> O[1," + std::to_string(1 + pick(4)) + "] q)";
      case 9:
        return "G (p -> G(0," + std::to_string(1 + pick(3)) + "] !q)";
      case 10:
        return "G (p -> (q S[1," + std::to_string(1 + pick(3)) + "] r))";
      default:
        return "G (p -> !q)";
    }
  }

  std::string constraints() {
    std::string out;
    const int n = pick(3) == 0 ? 2 : 1;
    for (int k = 0; k < n; ++k) {
      // Half from the fragment's generator, half the shapes robot
      // constraints usually have (those are more often satisfiable).
      std::string f = pick(2) ? formulas_.top(pick(3) == 0 ? 1 : 0) : typical();
      // The generator's atoms p, q, r become the problem's atoms (one each).
      const std::string p = atom(), q = atom(), r = atom();
      f = std::regex_replace(f, std::regex("\\bp\\b"), "\x01");
      f = std::regex_replace(f, std::regex("\\bq\\b"), "\x02");
      f = std::regex_replace(f, std::regex("\\br\\b"), "\x03");
      std::string g;
      for (char c : f) g += c == '\x01' ? p : c == '\x02' ? q : c == '\x03' ? r : std::string(1, c);
      out += "c" + std::to_string(k) + ": " + g + "\n";
    }
    return out;
  }

  std::mt19937 rng_;
  mtl2ta::testing::Generator formulas_;
  PipelineOptions options_;
  std::vector<std::string> objects_;
  int locations_ = 2;
  std::vector<int> exits_;
  bool two_templates_ = false;
};

}  // namespace gotiga::testing
