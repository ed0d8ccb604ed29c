#include "pic_flip.h"
// Placeholder: the GPU solver (helper "core") replaces this file.
