# tests for dynamics
