#include "gotiga/models/label_edit.hpp"

namespace gotiga::models {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

void conjoin_guard(Text& guard, const std::string& conjunct) {
  const std::string old = trimmed(guard.text);
  guard.text = old.empty() ? conjunct : conjunct + " && (" + old + ")";
  guard.modified = true;
}

void append_update(Text& update, const std::string& assignment) {
  const std::string old = trimmed(update.text);
  update.text = old.empty() ? assignment : old + ", " + assignment;
  update.modified = true;
}

}  // namespace gotiga::models
