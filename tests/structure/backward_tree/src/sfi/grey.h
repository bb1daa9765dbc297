// A lower module (sfi) that includes a higher one (track): check_layers.py must name line 3.
#pragma once
#include "track/tracker.h"
