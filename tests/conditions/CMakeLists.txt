# tests/conditions
