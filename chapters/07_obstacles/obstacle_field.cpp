#include "obstacle_field.h"
