#pragma once
// The files one run reads and writes, each named as the user gave it (the
// option or argument), so that an output that is the same file as an input,
// or as another output, is refused (exit 2, naming both) before anything is
// read or written. "The same file" is by identity: device and inode when
// both exist (so ./p.golog, symbolic and hard links count), the canonical
// path otherwise. Devices and pipes (/dev/null, /dev/stdout) are written in
// place and never compared.

#include <string>
#include <vector>

#include "gotiga/exporters/uppaal_xml.hpp"

namespace gotiga::exporters {

class FileRoles {
 public:
  // `role` is how the user named it: "-o", "--platform", "PROGRAM.golog".
  void input(const std::string& role, const std::string& path);
  void output(const std::string& role, const std::string& path);
  // A UPPAAL XML output and, for tiga017, the .q written beside it.
  void xml_output(const std::string& role, const std::string& path, exporters::Profile profile);

  // A directory the run writes `files` into (created if missing).
  void output_directory(const std::string& role, const std::string& directory,
                        const std::vector<std::string>& files);

  // Throws models::InputError if an output is a directory (or an output
  // directory is something else), or is the same file as an input or as an
  // earlier output.
  void check() const;

 private:
  struct Named {
    std::string role;
    std::string path;
  };
  std::vector<Named> inputs_, outputs_, directories_;
};

}  // namespace gotiga::exporters
