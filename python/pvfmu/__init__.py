"""Python helpers around the ProtectionValve FMU: scenario files, an FMU2Slave runner, check
points. Used by the tests and by the main job."""
