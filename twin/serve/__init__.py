"""`twin serve`: the twin as an OPC UA server (asyncua) that a PLC, a SCADA or any client drives.

- `engine`: the served episode, stepped by the scenario's controllers or a client's commands
- `commands`: external control's command slots, held when stale, stopped by a watchdog
- `cell_commands`: cell-level control's setpoints per cell, held when stale, stopped by a watchdog
- `photo_eyes`: light barriers over the surface (the flow's own and `[[sensors.photo_eyes]]`)
- `address_space`: the nodes under namespace `urn:conveyor-twin` and the checks on writes
- `security`: the endpoint's address, users and passwords, certificates
- `server`: lockstep and realtime stepping, methods, signals
- `launch`: `twin serve` as a process of its own, for test harnesses and benchmarks

Needs the `serve` extra (`pip install 'conveyor-twin[serve]'`); the rest of the package does not import it.
"""

# twin serve --control: the twin's own controllers, a client's parcel twists, a client's cell setpoints
CONTROLS = ("internal", "external", "cells")
