#pragma once
// StudyError lives in util/ (library modules throw it too); this header keeps the
// study-side spelling.
#include "util/study_error.hpp"
