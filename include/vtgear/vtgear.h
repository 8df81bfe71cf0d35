/**
 * @file vtgear.h
 * @brief Umbrella header of libvtgear: includes every public header.
 *
 * libvtgear computes the coupled dynamics of a high-speed motor car, its traction transmission
 * (motor, flexible coupling, helical gear pair with time-varying mesh stiffness, backlash and
 * eccentricity) and the slab track beneath it.
 *
 * Thread safety: objects made from one ::vtg_context are used by one thread at a time; different
 * contexts may run on different threads at once. The library keeps no mutable global state.
 *
 * Every function that can fail returns an int status (VTG_OK or a negative VTG_E_* code) and
 * records a message on the context (vtg_context_last_message). The library never prints,
 * aborts or exits.
 */
#ifndef VTGEAR_VTGEAR_H
#define VTGEAR_VTGEAR_H

#include "vtgear/export.h"
#include "vtgear/core.h"
#include "vtgear/params.h"
#include "vtgear/track.h"
#include "vtgear/system.h"
#include "vtgear/elements.h"
#include "vtgear/integrator.h"
#include "vtgear/output.h"
#include "vtgear/signal.h"
#include "vtgear/traction.h"
#include "vtgear/gear.h"
#include "vtgear/contact.h"
#include "vtgear/wheelset.h"
#include "vtgear/coupling.h"
#include "vtgear/vehicle.h"

#endif /* VTGEAR_VTGEAR_H */
