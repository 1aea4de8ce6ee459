#include "hexapod/io/reading_units.hpp"

#include <cstdio>

namespace hexapod::io {

std::string reading_unit_symbols() {
  std::string list;
  for (const ReadingUnitSymbol& s : kReadingUnitSymbols)
    list += (list.empty() ? "" : ", ") + std::string(s.symbol);
  return list;
}

std::optional<ReadingUnitSymbol> reading_unit_symbol(std::string_view symbol) {
  for (const ReadingUnitSymbol& s : kReadingUnitSymbols)
    if (s.symbol == symbol) return s;
  return std::nullopt;
}

void set_reading_unit(std::string_view symbol, LegReadings* readings) {
  const ReadingUnitSymbol s = reading_unit_symbol(symbol).value();
  readings->unit = s.unit;
  if (s.unit == ReadingUnit::kLength) readings->length_unit_m = s.per_symbol;
}

std::string_view reading_unit_symbol_of(const LegReadings& readings) {
  for (const ReadingUnitSymbol& s : kReadingUnitSymbols)
    if (s.unit == readings.unit &&
        (s.unit != ReadingUnit::kLength || s.per_symbol == readings.length_unit_m))
      return s.symbol;
  return kReadingUnitSymbols.front().symbol;  // a length in another unit: shown in mm
}

std::string_view reading_unit_words(ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return "revolutions";
    case ReadingUnit::kCount:
      return "counts";
    case ReadingUnit::kLength:
      break;
  }
  return "lengths";
}

Dimension reading_dimension(ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return Dimension::kRevolutions;
    case ReadingUnit::kCount:
      return Dimension::kCounts;
    case ReadingUnit::kLength:
      break;
  }
  return Dimension::kLength;
}

Dimension gain_dimension(ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return Dimension::kLengthPerRevolution;
    case ReadingUnit::kCount:
      return Dimension::kLengthPerCount;
    case ReadingUnit::kLength:
      break;
  }
  return Dimension::kDimensionless;
}

DisplayUnit gain_unit(ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return {"mm/rev", 1e-3};
    case ReadingUnit::kCount:
      return {"nm/count", 1e-9};
    case ReadingUnit::kLength:
      break;
  }
  return {"m/m", 1};
}

std::string gain_text(double gain, ReadingUnit unit) {
  const DisplayUnit u = gain_unit(unit);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g", gain / u.si_per_unit);
  return unit == ReadingUnit::kLength ? std::string(buffer) : std::string(buffer) + " " + u.name;
}

std::string readings_key(std::string_view stem, ReadingUnit unit) {
  return std::string(stem) + "_" + reading_unit(unit).name;
}

std::string gains_key(std::string_view stem, ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return std::string(stem) + "_mm_per_rev";
    case ReadingUnit::kCount:
      return std::string(stem) + "_nm_per_count";
    case ReadingUnit::kLength:
      break;
  }
  return std::string(stem);
}

DisplayUnit reading_unit(ReadingUnit unit) {
  switch (unit) {
    case ReadingUnit::kRevolution:
      return {"rev", 1};
    case ReadingUnit::kCount:
      return {"count", 1};
    case ReadingUnit::kLength:
      break;
  }
  return {"mm", 1e-3};
}

}  // namespace hexapod::io
