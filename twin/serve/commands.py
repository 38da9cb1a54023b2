"""External control: the twists a client writes per parcel slot, held when stale and stopped by a watchdog.

A drive applies the last setpoint it received until a newer one comes; one that hears nothing for too long
stops (its watchdog). Each slot here does the same: a write since the last control step is fresh and is
applied at the next step exactly as written; without one the previous command is held and counted, and
after `watchdog` steps without a fresh command the slot's twist is zero until the client writes again.
"""

from __future__ import annotations

import numpy as np

from twin.episode import Command, Observation

AXES = ("Vx", "Vy", "Omega")  # the parcel-frame twist a slot's command holds [m/s, m/s, rad/s]


class CommandSlots:
    """The latest written twist of every parcel slot, how long it has gone unrefreshed, and what was counted."""

    def __init__(self, slots: int, watchdog: int) -> None:
        self.u = np.zeros((slots, 3))
        self.fresh = np.zeros(slots, dtype=bool)  # written since the last control step
        self.unrefreshed = np.zeros(slots, dtype=int)  # control steps since the last fresh command
        self.held = np.zeros(slots, dtype=int)  # steps a parcel on the surface ran on a stale command
        self.trips = np.zeros(slots, dtype=int)  # times the watchdog stopped the slot
        self.watchdog = watchdog

    def write(self, slot: int, axis: int, value: float) -> None:
        """A client wrote one axis of slot `slot`'s twist (checked by the address space before it gets here)."""
        self.u[slot, axis] = value
        self.fresh[slot] = True

    def command(self, obs: Observation) -> Command:
        """The twists for this step: fresh ones as written, stale ones held, expired ones zero; the counters updated."""
        u = self.u.copy()
        on = np.zeros(len(u), dtype=bool)
        on[obs.active] = True
        stale = on & ~self.fresh
        self.unrefreshed = np.where(self.fresh, 0, self.unrefreshed + 1)
        self.held += stale
        expired = stale & (self.unrefreshed > self.watchdog)
        self.trips += expired & (self.unrefreshed == self.watchdog + 1)
        u[expired] = 0.0
        self.fresh[:] = False
        return Command(u)

    def stopped(self) -> np.ndarray:
        """(slots,) whether the watchdog holds each slot's drives stopped."""
        return self.unrefreshed > self.watchdog
