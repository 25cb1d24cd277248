"""Validation harness of granularInterFoam."""
