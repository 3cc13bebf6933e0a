// `gotiga convert IN OUT [--profile P]`: UPPAAL XML → UPPAAL XML (profile
// uppaal5, uppaal4 or tiga017) or → Graphviz dot, chosen by OUT's extension.

#include <spdlog/spdlog.h>

#include <filesystem>
#include <string>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/cli/model_input.hpp"
#include "gotiga/exporters/dot.hpp"
#include "gotiga/exporters/file_roles.hpp"
#include "gotiga/exporters/uppaal_xml.hpp"
#include "gotiga/importers/uppaal_xml.hpp"
#include "gotiga/models/file_io.hpp"

namespace gotiga::cli {
namespace {

int run_convert(const po::variables_map& vm) {
  const auto in = vm["input"].as<std::string>();
  const auto out = vm["output"].as<std::string>();
  const auto profile_name = vm["profile"].as<std::string>();
  std::string ext = std::filesystem::path(out).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool to_dot = ext == ".dot" || ext == ".gv";
  if (!to_dot && ext != ".xml")
    throw models::InputError(models::SourceLocation{out, 0, 0, {}},
                             "cannot tell the output format from the extension '" + ext +
                                 "' (expected .xml for UPPAAL XML or .dot/.gv for Graphviz)");
  exporters::ExportOptions options;
  options.profile = exporters::parse_profile(profile_name);
  const std::string queries = vm.count("queries") ? vm["queries"].as<std::string>() : "";
  exporters::FileRoles files;
  add_model_input(files, "IN", in, "--queries", queries);
  if (to_dot)
    files.output("OUT", out);
  else
    files.xml_output("OUT", out, options.profile);
  files.check();

  models::Diagnostics diagnostics;
  models::Network network = importers::read_model(in, queries, diagnostics);
  diagnostics.throw_if_errors();  // nothing written
  if (to_dot) {
    exporters::DotOptions dot;
    if (vm.count("template")) {
      dot.only_template = vm["template"].as<std::string>();
      if (!network.find_template(dot.only_template))
        throw models::InputError(models::SourceLocation{in, 0, 0, {}},
                                 "no template named '" + dot.only_template + "'");
    }
    print_diagnostics(diagnostics);
    models::write_file_atomically(out, exporters::to_dot(network, dot));
  } else {
    try {
      exporters::write_uppaal_xml(out, network, options, diagnostics);
    } catch (const models::InputError&) {
      print_diagnostics(diagnostics);
      throw;
    }
    print_diagnostics(diagnostics);
  }
  spdlog::info("wrote {}", out);
  return exit_success;
}

const CommandRegistrar registrar{Command{
    "convert", "convert a UPPAAL model to another UPPAAL XML profile or to Graphviz dot",
    "gotiga convert IN.xml OUT.{xml,dot} [--profile uppaal5|uppaal4|tiga017]",
    [](po::options_description& options, po::positional_options_description& positional) {
      options.add_options()("input", po::value<std::string>()->required(), "input model (UPPAAL XML)")(
          "output", po::value<std::string>()->required(),
          "output file: .xml (UPPAAL XML) or .dot/.gv (Graphviz); written atomically")(
          "profile,p", po::value<std::string>()->default_value("uppaal5"),
          "XML profile: uppaal5 (flat-1_6, transition ids), uppaal4 (flat-1_2), tiga017 (flat-1_1 + sibling "
          ".q)")("queries", po::value<std::string>(),
                 "read queries from this .q file (replaces embedded ones)")(
          "template", po::value<std::string>(), "dot: draw only this template");
      positional.add("input", 1).add("output", 1);
    },
    run_convert}};

}  // namespace
}  // namespace gotiga::cli
