#include "results/csv_table.h"

#include <fmt/core.h>

#include "common/config_error.h"

namespace hrisim {

CsvTable ParseCsv(const std::string& text, const std::string& name) {
  CsvTable table;
  std::size_t pos = 0, line = 1;
  while (pos < text.size()) {
    const std::size_t start = pos, start_line = line;
    CsvRecord rec;
    std::string field;
    bool quoted = false, ended = false;
    while (pos < text.size()) {
      const char c = text[pos++];
      if (quoted) {
        if (c == '"' && pos < text.size() && text[pos] == '"') {
          field += '"';
          ++pos;
        } else if (c == '"') {
          quoted = false;
        } else {
          if (c == '\n') ++line;
          field += c;
        }
      } else if (c == '"' && field.empty()) {
        quoted = true;
      } else if (c == ',') {
        rec.fields.push_back(std::move(field));
        field.clear();
      } else if (c == '\n') {
        ++line;
        ended = true;
        break;
      } else {
        field += c;
      }
    }
    if (!ended) throw ConfigError(fmt::format("{}:{}: truncated record (no final newline)", name, start_line));
    rec.fields.push_back(std::move(field));
    rec.text = text.substr(start, pos - start);
    if (table.header.empty() && start == 0) {
      table.header = std::move(rec.fields);
      continue;
    }
    if (rec.fields.size() != table.header.size())
      throw ConfigError(
          fmt::format("{}:{}: {} fields, the header has {}", name, start_line, rec.fields.size(), table.header.size()));
    table.rows.push_back(std::move(rec));
  }
  return table;
}

int ColumnIndex(const CsvTable& table, const std::string& column) {
  for (std::size_t i = 0; i < table.header.size(); ++i)
    if (table.header[i] == column) return static_cast<int>(i);
  return -1;
}

}  // namespace hrisim
