# tests for trajectory
