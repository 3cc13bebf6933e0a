#include "gotiga/models/label_edit.hpp"

#include "gotiga/models/text.hpp"

namespace gotiga::models {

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
