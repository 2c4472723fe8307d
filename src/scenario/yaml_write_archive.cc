#include "scenario/yaml_write_archive.h"

namespace tacsim {

std::string YamlWriteArchive::Join(const std::vector<Line>& lines) {
  // comments start at a common column unless the text is longer
  constexpr size_t kCommentColumn = 44;
  std::string text;
  for (const Line& line : lines) {
    text += line.text;
    if (!line.comment.empty()) {
      text += std::string(
          line.text.size() + 2 <= kCommentColumn ? kCommentColumn - line.text.size() : 2, ' ');
      std::string comment = line.comment;
      for (char& c : comment) {
        if (c == '\n' || c == '\r') c = ' ';
      }
      text += "# " + comment;
    }
    text += '\n';
  }
  return text;
}

}  // namespace tacsim
