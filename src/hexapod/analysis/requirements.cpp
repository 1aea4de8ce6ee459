#include "hexapod/analysis/requirements.hpp"

namespace hexapod {

const char* source_kind_name(SourceKind kind) {
  switch (kind) {
    case SourceKind::kRfi:
      return "RFI";
    case SourceKind::kSpec:
      return "spec";
    case SourceKind::kNote:
      return "note";
    case SourceKind::kAssumption:
      return "assumption";
  }
  return "";
}

}  // namespace hexapod
