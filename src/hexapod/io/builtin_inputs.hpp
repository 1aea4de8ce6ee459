// The built-in defaults, compiled in at build time from the shipped files so that the binary and
// configs/ cannot disagree: the design (configs/decam-configuration-2.yaml, the note's
// configuration 2, Tables 1 and 2) and the requirement set (configs/requirements/decam-rfi.yaml).
#pragma once

namespace hexapod::io {

extern const char* const kDefaultDesignName;
extern const char* const kDefaultDesignText;
extern const char* const kDefaultRequirementsName;
extern const char* const kDefaultRequirementsText;

}  // namespace hexapod::io
