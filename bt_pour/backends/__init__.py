"""Backends: execute VerifiedTrajectories (kinematic simulation, physics, the UF850 through its SDK)."""
