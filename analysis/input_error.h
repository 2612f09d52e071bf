#pragma once
// InputError lives in common/input_error.h, below every layer; this forward
// keeps files that still name the old path building (to be removed once none do)
#include "common/input_error.h"
