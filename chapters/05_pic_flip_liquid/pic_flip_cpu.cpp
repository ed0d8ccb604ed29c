#include "pic_flip_cpu.h"
// Placeholder: the CPU twins (helper "twin") replace this file.
