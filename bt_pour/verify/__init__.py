"""Verify-then-act: only the verifier makes a VerifiedTrajectory, and backends run nothing else."""

from bt_pour.verify.verifier import VerifiedTrajectory, Verifier, VerifierSettings

__all__ = ["VerifiedTrajectory", "Verifier", "VerifierSettings"]
