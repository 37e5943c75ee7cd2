// SPDX-License-Identifier: BSD-3-Clause
#include "study/csv_fields.h"

#include <algorithm>

namespace swz::study {

std::string CsvField(const std::string& text) {
  const bool padded = !text.empty() && (text.front() == ' ' || text.back() == ' ');  // kept, not trimmed
  if (!padded && text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {

/// Drops trailing spaces and CR, but none of the first `kept` characters (a quoted part's).
void Trim(std::string* field, size_t kept) {
  while (field->size() > kept && (field->back() == ' ' || field->back() == '\r')) field->pop_back();
}

}  // namespace

std::vector<std::string> SplitCsvRecord(const std::string& text) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;  // inside a quoted part
  bool any = false;     // the field has a quoted part: no trimming inside it
  size_t kept = 0;      // field's length up to the end of its last quoted part
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (k + 1 < text.size() && text[k + 1] == '"') {
        field += '"';
        ++k;
      } else {
        quoted = false;
        kept = field.size();
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      Trim(&field, kept);
      fields.push_back(field);
      field.clear();
      any = false;
      kept = 0;
    } else if (c != ' ' || !field.empty() || any) {
      field += c;
    }
  }
  Trim(&field, kept);
  fields.push_back(field);
  return fields;
}

bool ReadCsvRecord(std::istream& in, std::string* record, int* lines) {
  if (!std::getline(in, *record)) return false;
  ++*lines;
  std::string more;
  while (std::count(record->begin(), record->end(), '"') % 2 == 1 && std::getline(in, more)) {
    ++*lines;
    if (!record->empty() && record->back() == '\r') record->pop_back();
    *record += '\n' + more;
  }
  return true;
}

}  // namespace swz::study
