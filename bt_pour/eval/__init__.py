"""Evaluation harness: randomised trials per task family, the seed's conditions, success with intervals."""
