// The higher module of the backward include in ../sfi/grey.h.
#pragma once
#include "sfi/grey.h"
