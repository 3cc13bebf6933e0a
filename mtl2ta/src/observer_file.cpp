#include "gotiga/mtl2ta/observer_file.hpp"

#include <set>

#include "gotiga/models/language/lexer.hpp"
#include "gotiga/mtl2ta/composition.hpp"
#include "gotiga/mtl2ta/grounding.hpp"

namespace gotiga::mtl2ta {

namespace {

namespace lang = models::language;

// Every word of `text` (an over-approximation of the names it declares: a
// name that occurs there is not declared again).
std::set<std::string> words_of(const std::string& text) {
  models::Diagnostics ignored;
  std::set<std::string> out;
  for (const lang::Token& t : lang::tokenize(text, {}, ignored))
    if (t.kind == lang::TokenKind::identifier) out.insert(std::string(t.text));
  return out;
}

const std::string open_inputs_comment =
    "// Open inputs: the names the constraints read. They stand for the program's and the\n"
    "// platform's globals; nothing in this file writes them (gotiga synth -o composes the\n"
    "// observers with the program and the platform).\n";

}  // namespace

models::Network observer_file(const ObserverSet& observers, const std::vector<Constraint>& constraints,
                              const ObserverFileInputs& inputs, models::Diagnostics& diagnostics) {
  const std::string program = inputs.program_declarations.empty()
                                  ? std::string()
                                  : open_inputs_comment +
                                        "// The program's names (docs/program-interface.md).\n" +
                                        inputs.program_declarations + "\n";
  if (inputs.platform) {
    models::Network network = *inputs.platform;
    compose_observers(network, observers, diagnostics);
    network.declarations.text = program + network.declarations.text;
    network.declarations.modified = true;
    return network;
  }
  models::Network network = observers.network();
  std::set<std::string> declared = words_of(program + network.declarations.text);
  std::string opened;
  auto open = [&](const std::string& type, const std::string& name) {
    if (!declared.insert(name).second) return;
    opened += type + " " + name + ";\n";
  };
  for (const Constraint& c : constraints)
    for (const Atom& a : atoms_of(*c.formula)) {
      if (a.kind == AtomKind::identifier) open("bool", a.name);
      if (a.kind != AtomKind::expression) continue;
      const std::vector<lang::Token> tokens = lang::tokenize(a.text, a.text_where, diagnostics);
      for (std::size_t k = 0; k < tokens.size(); ++k) {
        const lang::Token& t = tokens[k];
        if (t.kind != lang::TokenKind::identifier || lang::is_reserved_word(t.text)) continue;
        if (k > 0 && tokens[k - 1].is(".")) continue;  // the location of {P.l}, reported below
        if (k + 1 < tokens.size() && tokens[k + 1].is(".")) {
          diagnostics.error(a.where, "the location atom {" + a.text +
                                         "} needs the platform that declares it: give --platform to write "
                                         "the observers with it");
          continue;
        }
        if (k + 1 < tokens.size() && tokens[k + 1].is("(")) {
          diagnostics.error(a.where, "the atom {" + a.text + "} calls '" + std::string(t.text) +
                                         "', a function of the platform: give --platform to write the "
                                         "observers with it");
          continue;
        }
        open("int", std::string(t.text));
      }
    }
  std::string head = program;
  if (!opened.empty())
    head += (program.empty() ? open_inputs_comment : std::string()) +
            "// Names the constraints' atoms read (bool: a platform boolean; int: a name in {...}).\n" +
            opened;
  network.declarations.text = head + network.declarations.text;
  network.declarations.modified = true;
  return network;
}

}  // namespace gotiga::mtl2ta
