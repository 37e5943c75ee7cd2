// SPDX-License-Identifier: BSD-3-Clause
// CSV fields as RFC 4180 has them: a field holding a comma, a double quote, CR or LF is written between
// double quotes, a quote inside doubled. swz writes every text field (joint, link and pair names,
// reasons) with CsvField, and its readers (csv_readers.h) read such fields back.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace swz::study {

/// `text` as one CSV field: as it is, or quoted when it holds a comma, quote, CR or LF, or begins or ends
/// with a space (which the readers trim from a field that is not quoted).
std::string CsvField(const std::string& text);

/// The fields of one CSV record `text`: split at commas outside quotes, quoted fields unquoted ("" is
/// one quote); outside quotes, leading spaces and trailing spaces / CR of each field are trimmed.
std::vector<std::string> SplitCsvRecord(const std::string& text);

/// Reads one record from `in` into `record`: a line, and the lines after it while a quoted field is
/// still open (its line breaks kept as LF). `*lines` grows by the lines read. False at the end.
bool ReadCsvRecord(std::istream& in, std::string* record, int* lines);

}  // namespace swz::study
