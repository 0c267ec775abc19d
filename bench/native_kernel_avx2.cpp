#include "native_kernel.cpp"
