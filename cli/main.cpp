// The `gotiga` command: global options, subcommand dispatch, exit codes.

#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "gotiga/cli/command.hpp"
#include "gotiga/cli/diagnostic_output.hpp"
#include "gotiga/cli/logging.hpp"
#include "gotiga/cli/progress.hpp"
#include "gotiga/models/fatal_signals.hpp"

namespace {

using namespace gotiga::cli;

void print_usage(std::ostream& out) {
  out << "usage: gotiga [--version] [--help] [-v|-q] <command> [options] [arguments]\n\n"
         "commands:\n";
  for (const Command* c : registered_commands()) {
    std::string name = c->name;
    name.resize(std::max<std::size_t>(name.size(), 12), ' ');
    out << "  " << name << "  " << c->summary << "\n";
  }
  out << "\nRun 'gotiga <command> --help' for the options of a command.\n"
         "Exit codes: 0 success/satisfied, 1 not satisfied, 2 bad input, 3 resource limit or internal "
         "error.\n";
}

void add_common_options(po::options_description& options) {
  options.add_options()("help,h", "show this help")(
      "verbose,v", "log more (info); repeat as --debug for debug")("debug", "log everything (debug)")(
      "quiet,q", "log errors only, show no progress")(
      "progress", "show the progress of long searches on stderr even when it is not a terminal");
}

int verbosity_of(const po::variables_map& vm) {
  if (vm.count("quiet")) return -1;
  if (vm.count("debug")) return 2;
  if (vm.count("verbose")) return 1;
  return 0;
}

int usage_error(const std::string& reason) {
  std::cerr << "gotiga: " << reason << "\n";
  print_usage(std::cerr);
  return exit_bad_input;
}

template <typename T>
bool has_type(const po::value_semantic* semantic) {
  return dynamic_cast<const po::typed_value<T>*>(semantic) != nullptr;
}

// Boost reads "-1" into an unsigned option by wrapping it around
// (--max-states -1 ran without a limit, --seed -1 became 18446744073709551615):
// a minus sign in the value of any unsigned option is refused instead.
void refuse_negative_unsigned_values(const po::parsed_options& parsed,
                                     const po::options_description& options) {
  for (const auto& option : parsed.options) {
    const po::option_description* description = options.find_nothrow(option.string_key, false);
    if (!description) continue;
    const po::value_semantic* semantic = description->semantic().get();
    if (!has_type<unsigned long>(semantic) && !has_type<unsigned long long>(semantic) &&
        !has_type<unsigned>(semantic) && !has_type<unsigned short>(semantic))
      continue;
    for (const auto& value : option.value) {
      const auto first = value.find_first_not_of(" \t");
      if (first != std::string::npos && value[first] == '-')
        throw po::error("the argument ('" + value + "') for option '--" + option.string_key +
                        "' is invalid: it must be a whole number, 0 or more");
    }
  }
}

int run_command(const Command& command, const std::vector<std::string>& args, int global_verbosity,
                bool global_progress) {
  po::options_description options(command.synopsis.empty() ? "gotiga " + command.name : command.synopsis);
  po::positional_options_description positional;
  command.define(options, positional);
  add_common_options(options);
  po::variables_map vm;
  try {
    const po::parsed_options parsed =
        po::command_line_parser(args).options(options).positional(positional).run();
    refuse_negative_unsigned_values(parsed, options);
    po::store(parsed, vm);
    if (vm.count("help")) {
      std::cout << command.summary << "\n\n" << options << "\n";
      return exit_success;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gotiga " << command.name << ": " << e.what() << "\n" << options << "\n";
    return exit_bad_input;
  }
  const int verbosity = verbosity_of(vm) != 0 ? verbosity_of(vm) : global_verbosity;
  configure_logging(verbosity);
  choose_progress(global_progress || vm.count("progress") > 0, verbosity < 0);
  try {
    return command.run(vm);
  } catch (...) {
    // One mapping of failures to exit codes and one rendering for all subcommands.
    return report_failure(command.name, vm.count("json") > 0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  gotiga::models::remove_temporaries_on_fatal_signals();
  std::vector<std::string> args(argv + 1, argv + argc);
  // Global options come before the subcommand name.
  std::size_t first = 0;
  while (first < args.size() && !args[first].empty() && args[first][0] == '-') ++first;
  std::vector<std::string> global_args(args.begin(), args.begin() + static_cast<long>(first));

  po::options_description global("global options");
  global.add_options()("version", "print the version and exit");
  add_common_options(global);
  po::variables_map gvm;
  try {
    po::store(po::command_line_parser(global_args).options(global).run(), gvm);
    po::notify(gvm);
  } catch (const po::error& e) {
    return usage_error(e.what());
  }
  if (gvm.count("version")) {
    std::cout << "gotiga " << GOTIGA_VERSION << "\n";
    return exit_success;
  }
  if (gvm.count("help")) {
    print_usage(std::cout);
    return exit_success;
  }
  configure_logging(verbosity_of(gvm));
  if (first == args.size()) return usage_error("no command given");

  const std::string& name = args[first];
  const Command* command = find_command(name);
  if (!command) return usage_error("unknown command '" + name + "'");

  std::vector<std::string> rest(args.begin() + static_cast<long>(first) + 1, args.end());
  return run_command(*command, rest, verbosity_of(gvm), gvm.count("progress") > 0);
}
