#pragma once
// The unit of every column of the data tables `gts verify` writes (the units line of their
// CSVs, io/csv.hpp): ASCII, "1" when dimensionless, "mixed" for norms of the modelling error
// σ, whose entries σ_i (analysis/modelling_error.hpp) carry rad/s^i.
#include <string>

namespace gts {

// "" for a column name the table does not know: csv_text then refuses the file, so a new
// column without a unit fails `gts verify` and its tests.
std::string verify_column_unit(const std::string& column);

}  // namespace gts
