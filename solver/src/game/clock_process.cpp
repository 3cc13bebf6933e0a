#include "game/clock_process.hpp"

#include "gotiga/models/declaration_edit.hpp"
#include "gotiga/models/diagnostics.hpp"

namespace gotiga::solver::game {

models::Template& add_clock_process(models::Network& network, const models::language::CheckedQuery& query,
                                    const std::string& process, const std::string& clock,
                                    const std::string& invariant, const std::string& role) {
  for (const auto& t : network.templates)
    if (t.name.text == process)
      throw models::InputError(query.where,
                               "the model already has a template named " + process + ", " + role);
  models::Template added;
  added.name.text = process;
  added.declarations.text = "clock " + clock + ";";
  models::Location run;
  run.id = process + "_run";
  run.name = models::Text{"Run", {}, {}, false};
  run.internal_name = "Run";
  run.invariant.text = invariant;
  added.locations.push_back(run);
  added.initial = run.id;
  network.templates.push_back(std::move(added));
  models::Diagnostics diagnostics;
  const models::SystemSection section = models::read_system_section(network, diagnostics);
  if (diagnostics.has_errors() || !models::add_processes(network.system, section, {process}))
    throw models::InputError(query.where, "the model has no system line to add " + role + " to");
  return network.templates.back();
}

}  // namespace gotiga::solver::game
