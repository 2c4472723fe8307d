#pragma once
// a back-arrow for the layer check to find
#include "core/time.h"
#include "sim/simulation.h"
