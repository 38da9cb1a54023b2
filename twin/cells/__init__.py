"""Cell kinds: everything that depends on the hardware of one conveyor cell (`twin.registry.CELLS` lists them).

A kind says where its cells are, what each cell's actuators can do, how one cell is built in MuJoCo,
how its joints are read and driven, and how it is drawn; `base.CellKind` is the protocol. The plants,
the allocation stage, the MJCF builder and the recording take a kind and never ask which one it is.
A kind's module stays light (MuJoCo is imported where a model is built or read): the registry
imports it for its config table when a scenario is read.
"""
