#include "gotiga/exporters/graphviz.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "gotiga/models/file_io.hpp"

extern char** environ;

namespace gotiga::exporters {

bool graphviz_installed() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/dot";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::optional<std::string> render_png(const std::string& dot_file) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  std::string program = "dot", format = "-Tpng", input = dot_file;
  std::vector<char*> argv{program.data(), format.data(), input.data(), nullptr};
  pid_t child = 0;
  const int spawned = posix_spawnp(&child, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  std::string image;
  if (spawned == 0) {
    char buffer[65536];
    for (;;) {
      const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      image.append(buffer, static_cast<std::size_t>(n));
    }
  }
  ::close(pipe_fds[0]);
  if (spawned != 0) return std::nullopt;
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || image.empty()) return std::nullopt;
  return image;
}

bool write_dot_file(const std::string& path, const std::string& text, bool png,
                    std::vector<std::string>& written) {
  models::write_file_atomically(path, text);
  written.push_back(path);
  if (!png) return true;
  const std::string image = path.substr(0, path.size() - 4) + ".png";
  const auto png_image = render_png(path);
  if (!png_image) return false;
  models::write_file_atomically(image, *png_image);
  written.push_back(image);
  return true;
}

}  // namespace gotiga::exporters
