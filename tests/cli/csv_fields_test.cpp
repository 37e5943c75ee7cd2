// SPDX-License-Identifier: BSD-3-Clause
// CSV fields (src/study/csv_fields.h) and the readers built on them (csv_readers.h): a name with a
// comma, a quote, CR or LF is written as one RFC 4180 field and read back as it was, so that a table
// swz wrote with such a name is read back by swz path (issue 37, item 9).
#include "study/csv_fields.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/io/csv_readers.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;
namespace {

TEST(CsvFields, PlainTextStaysAsItIs) {
  EXPECT_EQ(CsvField("platform_socket1"), "platform_socket1");
  EXPECT_EQ(CsvField(""), "");
}

TEST(CsvFields, AwkwardNamesAreQuotedAndReadBack) {
  const std::vector<std::string> names = {"a,b", "say \"hi\"", "two\nlines", "cr\r", "\"", ",", " padded "};
  std::string record = "1.5";
  for (const std::string& name : names) record += "," + CsvField(name);
  std::istringstream in(record + "\nnext,row\n");
  std::string read;
  int lines = 0;
  ASSERT_TRUE(ReadCsvRecord(in, &read, &lines));
  EXPECT_EQ(lines, 2);  // the quoted line break joins two lines into one record
  const std::vector<std::string> fields = SplitCsvRecord(read);
  ASSERT_EQ(fields.size(), names.size() + 1);
  EXPECT_EQ(fields[0], "1.5");
  for (size_t k = 0; k < names.size(); ++k) EXPECT_EQ(fields[k + 1], names[k]) << k;
  ASSERT_TRUE(ReadCsvRecord(in, &read, &lines));
  EXPECT_EQ(SplitCsvRecord(read), (std::vector<std::string>{"next", "row"}));
  EXPECT_FALSE(ReadCsvRecord(in, &read, &lines));
}

TEST(CsvFields, UnquotedFieldsAreTrimmedAsBefore) {
  EXPECT_EQ(SplitCsvRecord(" 1, 2 ,3\r"), (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(SplitCsvRecord("a,,b"), (std::vector<std::string>{"a", "", "b"}));
}

TEST(CsvFields, ASliceTableWithAQuotedNameReadsBackEveryRow) {
  // Two rows whose element names hold a comma and a line break: each is still one row.
  const std::string table = "z_m,r_s3_deg,s3_element\n0.6,10.5," + CsvField("joint,with comma") +
                            "\n0.7,11.5," + CsvField("joint\nwith \"break\"") + "\n0.8,12.5,plain\n";
  std::istringstream in(table);
  const SwzTable read = ParseSliceTable(in, "slices.csv");
  ASSERT_EQ(read.z_m.size(), 3u);
  EXPECT_DOUBLE_EQ(read.z_m[2], 0.8);
}

TEST(CsvFields, ARowsNumberIsTheLineItStartsOn) {
  const std::string table = "z_m,r_s3_deg,s3_element\n0.6,1," + CsvField("a\nb") + "\n0.5,1,x\n";
  std::istringstream in(table);
  try {
    ParseSliceTable(in, "t.csv");
    FAIL() << "a decreasing z_m was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:4: z_m must increase");
  }
}

}  // namespace
}  // namespace swz::cli
