#include "mapcomm/core/Codebook.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mapcomm {
namespace {

std::string trimRight(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

CompressionTemplate buildTemplate(const std::string& name, const std::vector<std::string>& grid,
                                  const WindowShape& window, const std::string& source, int line) {
  CompressionTemplate t;
  t.name = name;
  std::map<char, std::size_t> groupOfLabel;
  for (int r = 0; r < window.rows; ++r) {
    for (int c = 0; c < window.cols; ++c) {
      const char label = grid[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      const int offset = r * window.cols + c;
      if (label == '.') continue;
      if (label == '#') {
        t.groups.push_back({offset});
        continue;
      }
      if (label == ' ' || label == '\t') fail(source, line + r, "blank label in template '" + name + "'");
      auto it = groupOfLabel.find(label);
      if (it == groupOfLabel.end()) {
        groupOfLabel[label] = t.groups.size();
        t.groups.push_back({offset});
      } else {
        t.groups[it->second].push_back(offset);
      }
    }
  }
  if (t.groups.empty()) fail(source, line, "template '" + name + "' has no labelled cell (all '.')");
  return t;
}

}  // namespace

Codebook Codebook::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open template codebook file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

Codebook Codebook::parse(const std::string& text, const std::string& source) {
  Codebook book;
  std::istringstream in(text);
  std::string raw;
  int lineNo = 0;
  std::string pendingName;
  int pendingLine = 0;
  std::vector<std::string> pendingGrid;

  auto finishTemplate = [&]() {
    if (pendingName.empty()) return;
    if (static_cast<int>(pendingGrid.size()) != book.window_.rows)
      fail(source, pendingLine, "template '" + pendingName + "' has " + std::to_string(pendingGrid.size()) +
                                    " rows, the window has " + std::to_string(book.window_.rows));
    book.templates_.push_back(buildTemplate(pendingName, pendingGrid, book.window_, source, pendingLine + 1));
    pendingName.clear();
    pendingGrid.clear();
  };

  while (std::getline(in, raw)) {
    ++lineNo;
    const std::string line = trimRight(raw);
    const bool insideGrid = !pendingName.empty() && static_cast<int>(pendingGrid.size()) < book.window_.rows;
    if (line.empty() || (line[0] == '#' && !insideGrid)) continue;  // '#' inside a grid is a label
    if (line.rfind("window ", 0) == 0) {
      if (book.window_.rows != 0) fail(source, lineNo, "second 'window' line");
      std::istringstream fields(line.substr(7));
      if (!(fields >> book.window_.rows >> book.window_.cols) || book.window_.rows <= 0 ||
          book.window_.cols <= 0 || book.window_.rows % 2 == 0 || book.window_.cols % 2 == 0)
        fail(source, lineNo, "'window' needs two odd positive sizes, e.g. 'window 15 15'");
      continue;
    }
    if (line.rfind("template", 0) == 0) {
      if (book.window_.rows == 0) fail(source, lineNo, "'template' before the 'window' line");
      finishTemplate();
      pendingName = line.size() > 9 ? line.substr(9) : std::string();
      if (pendingName.empty()) fail(source, lineNo, "'template' needs a name");
      pendingLine = lineNo;
      continue;
    }
    if (pendingName.empty()) fail(source, lineNo, "unexpected line outside a template: '" + line + "'");
    if (static_cast<int>(line.size()) != book.window_.cols)
      fail(source, lineNo, "row of template '" + pendingName + "' has " + std::to_string(line.size()) +
                               " cells, the window has " + std::to_string(book.window_.cols));
    if (static_cast<int>(pendingGrid.size()) >= book.window_.rows)
      fail(source, lineNo, "template '" + pendingName + "' has more rows than the window");
    pendingGrid.push_back(line);
  }
  finishTemplate();
  if (book.window_.rows == 0) fail(source, 0, "missing 'window <rows> <cols>' line");
  if (book.templates_.empty()) fail(source, 0, "no template defined");
  return book;
}

int Codebook::fullResolutionIndex() const {
  for (int i = 0; i < size(); ++i) {
    if (templates_[static_cast<std::size_t>(i)].compressedCellCount() == window_.cellCount()) return i;
  }
  return -1;
}

void Codebook::checkIndexBits(int indexBits, const std::string& source) const {
  if (indexBits < 0 || indexBits > 16)
    throw std::invalid_argument(source + ": bits.index must be in [0, 16], got " + std::to_string(indexBits));
  if (static_cast<long long>(size()) > (1LL << indexBits))
    throw std::invalid_argument(source + ": codebook has " + std::to_string(size()) +
                                " templates, more than 2^bits.index = " + std::to_string(1LL << indexBits));
}

}  // namespace mapcomm
