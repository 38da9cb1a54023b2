"""Controllers for the parcel's unicycle abstraction; the registry (`twin.registry.CONTROLLERS`) lists them."""
