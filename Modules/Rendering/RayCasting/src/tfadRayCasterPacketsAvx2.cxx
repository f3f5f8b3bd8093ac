// The packet march in AVX2 registers, eight rays at a time (RayCaster::RenderWith dispatches).
#include "tfadPacketLanesAvx2.h"

#include "tfadPacketMarch.hxx"
