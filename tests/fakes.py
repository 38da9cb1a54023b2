"""A fake plant answering the Plant protocol: the episode core, flows and both envs run on it without MuJoCo."""

from __future__ import annotations

import numpy as np

from twin.flow.geometry import footprints_at, overlapping
from twin.models import twist_step
from twin.plant.base import Scene, StepLog, planar_body_pose
from twin.status import OK, Outcome, RunStatus


class FakePlant:
    """Parcels that move exactly as commanded (the twist held for Ts); faults at step `fault`; records its calls."""

    def __init__(self, setup, fault=None, lookahead=False):
        self.x = setup.start_poses.copy()
        self.ts = setup.scenario.controller.ts
        self.fault, self.k = fault, 0
        self.lookahead = lookahead
        self.outcome: Outcome = OK
        self.log = StepLog()
        self.commands: list[np.ndarray] = []
        self.expected: list[list[np.ndarray]] = []
        self.shapes = list(setup.shapes)
        self.placed: list[tuple[int, int]] = []  # (step, slot)
        self.parked: list[tuple[int, int]] = []

    def observe(self):
        return self.x.copy()

    def twists(self):
        return np.zeros_like(self.x)

    def expect(self, predicted):
        assert self.lookahead, "expect() on a plant that does not look ahead"
        self.expected.append([p.copy() for p in predicted])

    def step(self, u):
        self.commands.append(np.array(u))
        self.log.body_pose.append(planar_body_pose(self.x))
        self.x = twist_step(self.x, np.asarray(u, dtype=float), self.ts)
        if self.k == self.fault:
            self.outcome = Outcome(RunStatus.PLANT_FAULT, "fell off")
        self.k += 1

    def place(self, j, shape, pose, twist, limits):
        self.x[j] = pose
        self.shapes[j] = shape
        self.placed.append((self.k, j))

    def park(self, j, pose):
        self.x[j] = pose
        self.parked.append((self.k, j))

    def parcel_contacts(self, slots):
        outlines = {int(j): footprints_at(self.shapes[j].footprint, self.x[j])[0] for j in slots}
        pairs = set()
        for a in outlines:
            for b in outlines:
                if a < b and overlapping(outlines[a][None], outlines[b][None])[0]:
                    pairs.add((a, b))
        return pairs

    def metrics(self):
        return {"fake_steps": self.k}

    def scene(self):
        return Scene(parcels=[])

    def enable_camera(self, fps):
        raise AssertionError("not asked for")
