"""Tests of the goal language (mocct_smt.goals)."""
