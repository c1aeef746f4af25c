#pragma once
// One file a study was read from, as read: the study itself or a base it extends
// (study/study_inheritance.hpp). Its bytes are hashed into the provenance of results and
// into the --resume fingerprint.
#include <filesystem>
#include <string>

namespace smctune {

struct StudySourceFile {
  std::filesystem::path path;  // as given (the study) or resolved (a base: parent / extends)
  std::string bytes;
};

}  // namespace smctune
