#include "obstacles_cpu.h"
