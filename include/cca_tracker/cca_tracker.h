#pragma once
// cca-tracker's public C++ interface: monocular 3-D head pose and facial
// animation tracking with the linear CCA tracker of Ybáñez Zepeda, Davoine
// and Charbit on the Candide-3 model. See docs/API.md.
//
// Model (model.h) → Start (start.h) + Options (options.h) → Tracker
// (tracker.h) → FrameResult (types.h); or track_video (video.h) for a file;
// every face of several pushed sources (sources.h);
// TRACK.csv and JSON lines of the results (formats.h).

#include "cca_tracker/formats.h"
#include "cca_tracker/model.h"
#include "cca_tracker/options.h"
#include "cca_tracker/sources.h"
#include "cca_tracker/start.h"
#include "cca_tracker/tracker.h"
#include "cca_tracker/types.h"
#include "cca_tracker/version.h"
#include "cca_tracker/video.h"
