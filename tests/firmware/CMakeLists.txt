# tests for firmware/
