"""Tests of sumo_rl_drive.algos."""
