// `gotiga golog P.golog [-o pta.xml] [--profile P] [--dot pta.dot] [--json] [--max-locations N]`:
// a Golog program -> its program timed automaton (PTA) as UPPAAL XML and/or dot.

#include <spdlog/spdlog.h>

#include <iostream>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/exporters/dot.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/golog/checker.hpp"
#include "gotiga/golog/pta.hpp"
#include "gotiga/models/file_io.hpp"

namespace gotiga::cli {
namespace {

int run_golog(const po::variables_map& vm) {
  const auto input = vm["input"].as<std::string>();
  exporters::ExportOptions options;
  options.profile = exporters::parse_profile(vm["profile"].as<std::string>());
  golog::UnfoldOptions unfold;
  long cap = vm["max-locations"].as<long>();
  if (cap <= 0)
    throw models::InputError(models::SourceLocation{},
                             "--max-locations must be positive, got " + std::to_string(cap));
  unfold.max_locations = static_cast<std::size_t>(cap);
  exporters::FileRoles files;
  files.input("PROGRAM", input);
  if (vm.count("output")) files.xml_output("-o", vm["output"].as<std::string>(), options.profile);
  if (vm.count("dot")) files.output("--dot", vm["dot"].as<std::string>());
  files.check();

  models::Diagnostics diagnostics;
  golog::CheckedProgram program = golog::load_program_file(input, diagnostics);
  golog::PtaResult pta;
  try {
    pta = golog::translate(program, unfold, diagnostics);
  } catch (...) {
    print_diagnostics(diagnostics);
    throw;
  }
  const golog::SizeReport& report = pta.unfolding.report;
  spdlog::info("unfolded {}: {}", input, report.to_text());
  if (vm.count("output")) {
    const auto out = vm["output"].as<std::string>();
    try {
      exporters::write_uppaal_xml(out, pta.network, options, diagnostics);
    } catch (...) {
      print_diagnostics(diagnostics);
      throw;
    }
    spdlog::info("wrote {}", out);
  }
  if (vm.count("dot")) {
    const auto dot = vm["dot"].as<std::string>();
    models::write_file_atomically(dot, exporters::to_dot(pta.network));
    spdlog::info("wrote {}", dot);
  }
  print_diagnostics(diagnostics);
  if (vm.count("json"))
    std::cout << report.to_json() << "\n";
  else
    std::cout << input << ": PTA with " << report.to_text() << "\n";
  return exit_success;
}

const CommandRegistrar registrar{Command{
    "golog", "translate a Golog program into its program timed automaton (UPPAAL XML)",
    "gotiga golog PROGRAM.golog [-o PTA.xml] [--profile uppaal5|uppaal4|tiga017] [--dot PTA.dot] [--json] "
    "[--max-locations N]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("input", po::value<std::string>()->required(), "the Golog program")(
          "output,o", po::value<std::string>(), "write the PTA as UPPAAL XML here (atomically)")(
          "profile,p", po::value<std::string>()->default_value("uppaal5"),
          "XML profile: uppaal5, uppaal4, tiga017")("dot", po::value<std::string>(),
                                                    "also write the PTA as Graphviz dot")(
          "json", "print the size report as JSON")(
          "max-locations", po::value<long>()->default_value(1'000'000),
          "stop with a resource-limit error (exit 3) past this many PTA locations");
      positional.add("input", 1);
    },
    run_golog}};

}  // namespace
}  // namespace gotiga::cli
