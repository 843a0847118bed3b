# tests for disturbance
