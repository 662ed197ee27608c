#pragma once
// A CSV file or text read back whole, record by record, with the library's reader: shared by the
// tests of the files a sweep and a study write.

#include "sweeps/io/csv.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace stringbed::testing {

using CsvRecords = std::vector<std::vector<std::string>>;

inline CsvRecords read_records(std::istream& in)
{
    sweeps::CsvReader reader(in);
    CsvRecords records;
    std::vector<std::string> fields;
    while (reader.next(fields)) records.push_back(fields);
    return records;
}

inline CsvRecords read_records(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return read_records(in);
}

inline CsvRecords read_records_of_text(const std::string& text)
{
    std::istringstream in(text);
    return read_records(in);
}

}  // namespace stringbed::testing
