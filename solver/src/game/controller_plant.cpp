#include "controller_plant.hpp"

#include <algorithm>

#include "gotiga/models/language/lexer.hpp"
#include "gotiga/models/text.hpp"
#include "gotiga/solver/game/controller.hpp"

namespace gotiga::solver::game::controller_detail {

namespace lang = models::language;

void refuse(const std::string& what) {
  throw ControllerRefused("cannot export the controller exactly: " + what);
}

namespace {

std::string initialiser(const std::vector<std::int32_t>& values) {
  std::vector<std::string> parts;
  for (auto v : values) parts.push_back(std::to_string(v));
  std::string s = "{";
  s += models::join(parts, ", ");
  s += "}";
  return s;
}

// The local name of a process-owned clock or variable ("Plate(2).x" -> "x").
std::string local_name(const std::string& qualified, const std::string& process) {
  const std::string head = process + ".";
  if (qualified.rfind(head, 0) != 0) refuse("unexpected name '" + qualified + "' of process " + process);
  return qualified.substr(head.size());
}

}  // namespace

bool network_uses_prefix(const models::Network& network) {
  auto uses = [](const std::string& text) { return text.find(prefix) != std::string::npos; };
  if (uses(network.declarations.text) || uses(network.system.text) || uses(network.instantiation.text))
    return true;
  for (const auto& t : network.templates) {
    if (uses(t.name.text) || uses(t.parameters.text) || uses(t.declarations.text)) return true;
    for (const auto& e : t.edges)
      if (uses(e.select.text) || uses(e.guard.text) || uses(e.synchronisation.text) ||
          uses(e.assignment.text))
        return true;
  }
  return false;
}

PlantInstrumentation instrument_plant(const lang::CheckedSystem& system) {
  PlantInstrumentation out;
  const auto& network = *system.network;
  const auto process_count = system.processes.size();
  if (process_count == 0) refuse("the plant has no processes");
  if (!system.unanalysed.empty()) refuse("the plant uses " + system.unanalysed.front().construct);
  if (system.has_process_priorities || system.has_channel_priorities) refuse("the plant uses priorities");

  // Mirrors of process-owned clocks and variables, numbered per process in order.
  std::vector<std::int32_t> clock_base(process_count, 0), variable_base(process_count, 0);
  std::vector<std::vector<std::int32_t>> local_clocks(process_count), local_variables(process_count);
  for (std::int32_t c = 1; c < system.clock_count(); ++c) {
    const auto& clock = system.clocks[static_cast<std::size_t>(c)];
    if (clock.process >= 0) local_clocks[static_cast<std::size_t>(clock.process)].push_back(c);
  }
  for (std::size_t v = 0; v < system.variables.size(); ++v) {
    const auto& variable = system.variables[v];
    if (variable.process >= 0)
      local_variables[static_cast<std::size_t>(variable.process)].push_back(static_cast<std::int32_t>(v));
  }
  out.names.clock.assign(static_cast<std::size_t>(system.clock_count()), "");
  out.names.variable.assign(system.variables.size(), "");
  std::int32_t mirrored_clocks = 0, mirrored_variables = 0;
  std::vector<std::int32_t> mirror_initial;
  std::int32_t lowest = 0, highest = 1;
  for (std::size_t p = 0; p < process_count; ++p) {
    clock_base[p] = mirrored_clocks;
    for (auto c : local_clocks[p])
      out.names.clock[static_cast<std::size_t>(c)] =
          std::string(prefix) + "clk[" + std::to_string(mirrored_clocks++) + "]";
    variable_base[p] = mirrored_variables;
    for (auto v : local_variables[p]) {
      const auto& variable = system.variables[static_cast<std::size_t>(v)];
      out.names.variable[static_cast<std::size_t>(v)] =
          std::string(prefix) + "var[" + std::to_string(mirrored_variables++) + "]";
      mirror_initial.push_back(variable.initial);
      lowest = std::min(lowest, variable.lower);
      highest = std::max(highest, variable.upper);
    }
  }
  for (std::int32_t c = 1; c < system.clock_count(); ++c)
    if (out.names.clock[static_cast<std::size_t>(c)].empty())
      out.names.clock[static_cast<std::size_t>(c)] = system.clocks[static_cast<std::size_t>(c)].name;
  for (std::size_t v = 0; v < system.variables.size(); ++v)
    if (out.names.variable[v].empty()) out.names.variable[v] = system.variables[v].name;
  for (std::size_t p = 0; p < process_count; ++p)
    out.names.location.push_back(std::string(prefix) + "loc[" + std::to_string(p) + "]");

  // Processes of one template must have the same local clocks and variables
  // (same names, same order): the template's edges address them by offset.
  std::map<std::int32_t, std::vector<std::size_t>> by_template;
  for (std::size_t p = 0; p < process_count; ++p)
    by_template[system.processes[p].template_index].push_back(p);
  std::int32_t most_locations = 1;
  for (const auto& [t, members] : by_template) {
    out.instantiated.insert(t);
    const auto& first = system.processes[members.front()];
    most_locations = std::max(most_locations, static_cast<std::int32_t>(first.locations.size()));
    auto local_names = [&](std::size_t p) {
      std::vector<std::string> names;
      for (auto c : local_clocks[p])
        names.push_back(
            "clock " + local_name(system.clocks[static_cast<std::size_t>(c)].name, system.processes[p].name));
      for (auto v : local_variables[p])
        names.push_back(
            local_name(system.variables[static_cast<std::size_t>(v)].name, system.processes[p].name));
      return names;
    };
    const auto reference = local_names(members.front());
    for (auto p : members)
      if (local_names(p) != reference)
        refuse("processes " + first.name + " and " + system.processes[p].name + " of template " +
               first.template_name + " have different local clocks or variables");
    const auto& tmpl = network.templates[static_cast<std::size_t>(t)];
    if (!tmpl.branchpoints.empty()) refuse("template " + first.template_name + " has branchpoints");
    auto& edges = out.edges[t];
    edges.resize(tmpl.edges.size());
    std::vector<bool> seen(tmpl.edges.size(), false);
    for (auto p : members) {
      const auto& process = system.processes[p];
      for (const auto& edge : process.edges) {
        const auto k = static_cast<std::size_t>(edge.document_index);
        std::vector<std::string> parts;
        parts.push_back(std::string(prefix) + "loc[" + prefix + "pid] = " + std::to_string(edge.target));
        for (const auto& step : edge.update.steps) {
          if (step.kind != lang::UpdateStep::Kind::clock_reset) continue;
          if (!step.clock.constant || !step.value.constant)
            refuse("edge " + process.name + "." +
                   process.locations[static_cast<std::size_t>(edge.source)].name + "->" +
                   process.locations[static_cast<std::size_t>(edge.target)].name +
                   " resets a clock chosen at run time or to a computed value (" + step.clock.text + ")");
          const auto c = static_cast<std::int32_t>(*step.clock.constant);
          const auto& owned = local_clocks[p];
          const auto at = std::find(owned.begin(), owned.end(), c);
          if (at == owned.end()) continue;  // a global clock: visible as it is
          parts.push_back(std::string(prefix) + "clk[" + prefix + "cb[" + prefix + "pid] + " +
                          std::to_string(at - owned.begin()) + "] = " + std::to_string(*step.value.constant));
        }
        for (std::size_t o = 0; o < local_variables[p].size(); ++o) {
          const auto& variable = system.variables[static_cast<std::size_t>(local_variables[p][o])];
          const std::string name = local_name(variable.name, process.name);
          parts.push_back(std::string(prefix) + "var[" + prefix + "vb[" + prefix + "pid] + " +
                          std::to_string(o) + "] = " + (variable.is_bool ? "(" + name + " ? 1 : 0)" : name));
        }
        parts.push_back(std::string(prefix) + "moved = true");
        const std::string text = models::join(parts, ", ");
        if (!seen[k]) {
          edges[k].appended_update = text;
          seen[k] = true;
        } else if (edges[k].appended_update != text) {
          refuse("the instances of template " + first.template_name +
                 " reset different clocks on the same edge (reference parameters)");
        }
      }
    }
  }

  std::vector<std::int32_t> initial_locations;
  for (const auto& process : system.processes) initial_locations.push_back(process.initial_location);
  std::string& g = out.globals;
  g += "\n// --- gotiga closed loop: plant instrumentation for the controller (docs/controller.md) ---\n";
  g += "// Location of every process (the controller reads it; UPPAAL forbids location tests in guards).\n";
  g += "int[0," + std::to_string(most_locations - 1) + "] " + prefix + "loc[" +
       std::to_string(process_count) + "] = " + initialiser(initial_locations) + ";\n";
  if (mirrored_clocks > 0) {
    g += "// Copies of template-local clocks (reset with them), visible to every template.\n";
    g += std::string("clock ") + prefix + "clk[" + std::to_string(mirrored_clocks) + "];\n";
  }
  g += std::string("const int ") + prefix + "cb[" + std::to_string(process_count) +
       "] = " + initialiser(clock_base) + ";\n";
  if (mirrored_variables > 0) {
    g += "// Copies of template-local variables (written after every edge of their process).\n";
    g += "int[" + std::to_string(lowest) + "," + std::to_string(highest) + "] " + prefix + "var[" +
         std::to_string(mirrored_variables) + "] = " + initialiser(mirror_initial) + ";\n";
  }
  g += std::string("const int ") + prefix + "vb[" + std::to_string(process_count) +
       "] = " + initialiser(variable_base) + ";\n";
  g += "// Raised by every plant edge; the controller re-reads the state at once (urgent channel).\n";
  g += std::string("bool ") + prefix + "moved = false;\n";
  g += std::string("urgent broadcast chan ") + prefix + "resync;\n";
  return out;
}

namespace {

struct Edit {
  std::size_t offset;
  std::size_t length;
  std::string text;
};

// Index of the token closing the bracket opened at `open`, or npos.
std::size_t matching(const std::vector<lang::Token>& tokens, std::size_t open, std::size_t end) {
  int depth = 0;
  for (std::size_t k = open; k < end; ++k) {
    const auto& t = tokens[k];
    if (t.is("(") || t.is("[") || t.is("{")) ++depth;
    if (t.is(")") || t.is("]") || t.is("}"))
      if (--depth == 0) return k;
  }
  return std::string::npos;
}

// Names of the parameters in tokens (begin, end) (exclusive): the last
// identifier of each comma-separated part, before any array dimensions.
std::vector<std::string> parameter_names(const std::vector<lang::Token>& tokens, std::size_t begin,
                                         std::size_t end) {
  std::vector<std::string> names;
  std::size_t part = begin;
  int depth = 0;
  auto finish = [&](std::size_t stop) {
    std::size_t k = stop;
    while (k > part) {
      --k;
      if (tokens[k].is("]")) {
        int d = 0;
        while (k > part) {
          if (tokens[k].is("]")) ++d;
          if (tokens[k].is("[") && --d == 0) break;
          --k;
        }
        continue;
      }
      if (tokens[k].kind == lang::TokenKind::identifier) {
        names.emplace_back(tokens[k].text);
        return;
      }
    }
  };
  for (std::size_t k = begin; k < end; ++k) {
    if (tokens[k].is("(") || tokens[k].is("[")) ++depth;
    if (tokens[k].is(")") || tokens[k].is("]")) --depth;
    if (depth == 0 && tokens[k].is(",")) {
      finish(k);
      part = k + 1;
    }
  }
  if (end > begin) finish(end);
  return names;
}

// "base + (a - lo) * stride + ..." numbering the processes of one
// instantiation group in the order the checker enumerates them.
std::string process_number(const lang::CheckedSystem& system, const std::string& group,
                           const std::vector<std::string>& parameters) {
  std::vector<std::size_t> members;
  for (std::size_t p = 0; p < system.processes.size(); ++p) {
    const auto& name = system.processes[p].name;
    if (parameters.empty() ? name == group : name.rfind(group + "(", 0) == 0) members.push_back(p);
  }
  if (members.empty()) return "0";  // declared but not in the system line
  if (parameters.empty()) return std::to_string(members.front());
  const std::size_t n = parameters.size();
  std::vector<std::int64_t> lo(n, INT64_MAX), hi(n, INT64_MIN), stride(n, 1);
  for (auto p : members) {
    const auto& a = system.processes[p].arguments;
    if (a.size() != n) refuse("cannot number the processes of '" + group + "'");
    for (std::size_t k = 0; k < n; ++k) {
      lo[k] = std::min(lo[k], a[k]);
      hi[k] = std::max(hi[k], a[k]);
    }
  }
  for (std::size_t k = n - 1; k-- > 0;) stride[k] = stride[k + 1] * (hi[k + 1] - lo[k + 1] + 1);
  const auto base = static_cast<std::int64_t>(members.front());
  for (auto p : members) {
    std::int64_t number = base;
    for (std::size_t k = 0; k < n; ++k) number += (system.processes[p].arguments[k] - lo[k]) * stride[k];
    if (number != static_cast<std::int64_t>(p)) refuse("cannot number the processes of '" + group + "'");
  }
  std::string s = std::to_string(base);
  for (std::size_t k = 0; k < n; ++k) {
    s += " + (" + parameters[k] + " - (" + std::to_string(lo[k]) + "))";
    if (stride[k] != 1) s += " * " + std::to_string(stride[k]);
  }
  return s;
}

// The parameter list of a wrapper instantiation `T(params) = gotiga_T(...)`:
// the template's own list with every by-value parameter made const. UPPAAL
// passes an instantiation's parameters on only if they are constant
// (libutap: $Incompatible_argument), and a directly listed template's
// parameters are bound once per process anyway.
std::string constant_parameters(const std::string& text) {
  models::Diagnostics ignored;
  const auto tokens = lang::tokenize(text, {}, ignored);
  const std::size_t end = tokens.size() - 1;  // last is `end`
  struct Part {
    std::size_t offset;
    bool by_value = true;  // neither a reference nor already const
  };
  std::vector<Part> parts;
  int depth = 0;
  for (std::size_t k = 0; k < end; ++k) {
    const auto& t = tokens[k];
    if (parts.empty() || (depth == 0 && tokens[k - 1].is(","))) parts.push_back({t.offset});
    if (t.is("(") || t.is("[") || t.is("{")) ++depth;
    if (t.is(")") || t.is("]") || t.is("}")) --depth;
    if (t.is("&") || t.is("const")) parts.back().by_value = false;
  }
  std::string out;
  std::size_t copied = 0;
  for (const Part& part : parts) {
    if (!part.by_value) continue;
    out.append(text, copied, part.offset - copied);
    out += "const ";
    copied = part.offset;
  }
  out.append(text, copied, std::string::npos);
  return out;
}

}  // namespace

void rewrite_system(models::Network& network, const lang::CheckedSystem& system,
                    const std::set<std::int32_t>& instantiated, const std::string& controller) {
  if (!network.instantiation.text.empty() &&
      network.instantiation.text.find_first_not_of(" \t\r\n") != std::string::npos)
    refuse("the plant uses the old <instantiation> element");
  std::map<std::string, std::int32_t> template_index;
  for (std::size_t t = 0; t < network.templates.size(); ++t)
    template_index[network.templates[t].name.text] = static_cast<std::int32_t>(t);
  auto is_instantiated = [&](const std::string& name) {
    auto it = template_index.find(name);
    return it != template_index.end() && instantiated.count(it->second) > 0;
  };
  std::vector<std::string> original_parameters;
  for (const auto& t : network.templates) original_parameters.push_back(t.parameters.text);

  models::Diagnostics ignored;
  const std::string text = network.system.text;
  const auto tokens = lang::tokenize(text, {}, ignored);
  if (ignored.has_errors()) refuse("the system declarations cannot be read");
  const std::size_t count = tokens.size() - 1;  // last is `end`
  std::vector<Edit> edits;
  std::set<std::string> instantiation_names;
  std::set<std::string> direct;  // templates named in the system line
  std::size_t system_semicolon = std::string::npos;
  std::size_t system_start = std::string::npos;

  std::size_t start = 0;
  int depth = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const auto& t = tokens[k];
    if (t.is("(") || t.is("[") || t.is("{")) ++depth;
    if (t.is(")") || t.is("]") || t.is("}")) --depth;
    const bool ends =
        depth == 0 &&
        (t.is(";") || (t.is("}") && !(k + 1 < count && (tokens[k + 1].is(";") || tokens[k + 1].is(",")))));
    if (!ends) continue;
    const std::size_t s = start, e = k;  // statement tokens [s, e)
    start = k + 1;
    if (e <= s) continue;
    if (tokens[s].is("system")) {
      system_start = tokens[s].offset;
      system_semicolon = t.offset;
      for (std::size_t j = s + 1; j < e; ++j)
        if (tokens[j].kind == lang::TokenKind::identifier && is_instantiated(std::string(tokens[j].text)) &&
            !instantiation_names.count(std::string(tokens[j].text)))
          direct.insert(std::string(tokens[j].text));
      continue;
    }
    if (tokens[s].kind != lang::TokenKind::identifier) continue;
    std::size_t eq = s + 1;
    std::size_t params_end = s + 1;
    if (eq < e && tokens[eq].is("(")) {
      params_end = matching(tokens, eq, e);
      if (params_end == std::string::npos) continue;
      eq = params_end + 1;
    }
    if (eq + 2 >= e || !tokens[eq].is("=") || tokens[eq + 1].kind != lang::TokenKind::identifier ||
        !tokens[eq + 2].is("("))
      continue;
    const std::string tname(tokens[eq + 1].text);
    if (!is_instantiated(tname)) continue;
    const std::size_t close = matching(tokens, eq + 2, e);
    if (close != e - 1) continue;
    const std::string name(tokens[s].text);
    instantiation_names.insert(name);
    const auto params =
        params_end > s + 1 ? parameter_names(tokens, s + 2, params_end) : std::vector<std::string>{};
    const std::string number = process_number(system, name, params);
    const bool empty_arguments = close == eq + 3;
    edits.push_back({tokens[close].offset, 0, (empty_arguments ? "" : ", ") + number});
    edits.push_back({tokens[eq + 1].offset, tname.size(), "\x01" + tname});
  }
  if (system_semicolon == std::string::npos) refuse("the plant has no system line");

  // Templates named directly in the system line get a wrapper instantiation
  // under their own name (so that process names stay), the template itself a new name.
  std::string wrappers;
  for (const auto& name : direct) {
    const auto t = template_index.at(name);
    const auto& params_text = original_parameters[static_cast<std::size_t>(t)];
    models::Diagnostics d;
    const auto ptokens = lang::tokenize(params_text, {}, d);
    const auto params = parameter_names(ptokens, 0, ptokens.size() - 1);
    const std::string number = process_number(system, name, params);
    std::string args = models::join(params, ", ");
    wrappers += name;
    if (!params.empty()) {
      wrappers += '(';
      wrappers += constant_parameters(params_text);
      wrappers += ')';
    }
    wrappers += " = ";
    wrappers += prefix;
    wrappers += name + "(" + args + (args.empty() ? "" : ", ") + number + ");\n";
  }
  // Renamed templates inside instantiations.
  for (auto& e : edits)
    if (!e.text.empty() && e.text[0] == '\x01') {
      const std::string tname = e.text.substr(1);
      e.text = direct.count(tname) ? std::string(prefix) + tname : tname;
    }
  edits.push_back({system_semicolon, 0, ", " + controller});
  if (!wrappers.empty())
    edits.push_back({system_start, 0, "// gotiga closed loop: numbered instances\n" + wrappers});
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.offset > b.offset; });
  std::string rewritten = text;
  for (const auto& e : edits) rewritten.replace(e.offset, e.length, e.text);
  network.system.text = rewritten;
  network.system.modified = true;

  for (auto t : instantiated) {
    auto& tmpl = network.templates[static_cast<std::size_t>(t)];
    const bool blank = tmpl.parameters.text.find_first_not_of(" \t\r\n") == std::string::npos;
    tmpl.parameters.text =
        (blank ? std::string() : tmpl.parameters.text + ", ") + "const int " + prefix + "pid";
    tmpl.parameters.modified = true;
    if (direct.count(tmpl.name.text)) {
      tmpl.name.text = prefix + tmpl.name.text;
      tmpl.name.modified = true;
    }
  }
}

}  // namespace gotiga::solver::game::controller_detail
