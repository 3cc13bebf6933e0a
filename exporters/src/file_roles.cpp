#include "gotiga/exporters/file_roles.hpp"

#include <sys/stat.h>

#include <filesystem>

#include "gotiga/models/diagnostics.hpp"

namespace gotiga::exporters {

namespace {

struct Identity {
  bool exists = false;
  bool special = false;  // a device or a pipe (/dev/null, a terminal): written in place, never destroyed
  dev_t device = 0;
  ino_t inode = 0;
  std::string canonical;  // for files that do not exist yet
};

Identity identity_of(const std::string& path) {
  Identity id;
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {  // follows symbolic links
    id.exists = true;
    id.special = !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode);
    id.device = info.st_dev;
    id.inode = info.st_ino;
  }
  std::error_code ec;
  id.canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
  return id;
}

bool same_file(const Identity& a, const Identity& b) {
  if (a.special || b.special) return false;
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  return !a.exists && !b.exists && a.canonical == b.canonical;
}

std::string described(const std::string& role, const std::string& path) {
  return role == path ? path : role + " " + path;
}

}  // namespace

void FileRoles::input(const std::string& role, const std::string& path) {
  inputs_.push_back({role, path});
}

void FileRoles::output(const std::string& role, const std::string& path) {
  outputs_.push_back({role, path});
}

void FileRoles::xml_output(const std::string& role, const std::string& path, exporters::Profile profile) {
  output(role, path);
  const std::string queries = exporters::query_file_beside(path, profile);
  if (!queries.empty()) output("the query file of " + role + " (tiga017)", queries);
}

void FileRoles::output_directory(const std::string& role, const std::string& directory,
                                 const std::vector<std::string>& files) {
  directories_.push_back({role, directory});
  for (const auto& f : files) output(role, (std::filesystem::path(directory) / f).string());
}

void FileRoles::check() const {
  for (const auto& d : directories_) {
    std::error_code ec;
    if (std::filesystem::exists(d.path, ec) && !std::filesystem::is_directory(d.path, ec))
      throw models::InputError(models::SourceLocation{d.path, 0, 0, {}},
                               described(d.role, d.path) + " is not a directory: nothing is written");
  }
  std::vector<Identity> inputs;
  for (const auto& in : inputs_) inputs.push_back(identity_of(in.path));
  std::vector<Identity> outputs;
  for (const auto& out : outputs_) {
    const Identity id = identity_of(out.path);
    const models::SourceLocation where{out.path, 0, 0, {}};
    std::error_code ec;
    if (std::filesystem::is_directory(out.path, ec))
      throw models::InputError(
          where, "the output " + described(out.role, out.path) + " is a directory: nothing is written");
    for (std::size_t i = 0; i < inputs_.size(); ++i)
      if (inputs[i].exists && same_file(id, inputs[i]))
        throw models::InputError(where, "the output " + described(out.role, out.path) + " is the input " +
                                            described(inputs_[i].role, inputs_[i].path) +
                                            ": it would be destroyed, nothing is written");
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (same_file(id, outputs[i]))
        throw models::InputError(where, "the outputs " + described(outputs_[i].role, outputs_[i].path) +
                                            " and " + described(out.role, out.path) +
                                            " are the same file: nothing is written");
    outputs.push_back(id);
  }
}

}  // namespace gotiga::exporters
