#include "wake.h"
