# tests/generator
