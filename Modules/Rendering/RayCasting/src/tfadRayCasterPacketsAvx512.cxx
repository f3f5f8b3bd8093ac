// The packet march in AVX-512 registers, sixteen rays at a time (RayCaster::RenderWith dispatches).
#include "tfadPacketLanesAvx512.h"

#include "tfadPacketMarch.hxx"
