"""The FMU in a second importer: the Open Simulation Platform's libcosim, which loads FMUs
through the FMI Library (modelDescription parsing, symbol loading, its own call sequence)."""

import libcosimpy  # noqa: F401  (pinned in requirements.txt: a missing importer is a failure)


def test_libcosim_runs_the_fill_up_to_the_check_points(fmu_path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(1e6))  # 1 ms in ns
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu_path), instance_name="pv"))
    refs = {v.name.decode() if isinstance(v.name, bytes) else v.name: v.reference
            for v in ex.slave_variables(slave_index=idx)}
    assert {"p1", "p2", "sigmaC", "hybrid.pvSection", "solverSteps"} <= set(refs)
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    assert ex.simulate_until(target_time=int(2e9))
    p1, p2 = obs.last_real_values(slave_index=idx, variable_references=[refs["p1"], refs["p2"]])
    assert abs(p1 - 7.26850e5) < 1e-3 * 7.26850e5
    assert abs(p2 - 7.26841e5) < 1e-3 * 7.26841e5
    steps, open_ = obs.last_integer_values(slave_index=idx, variable_references=[refs["solverSteps"], refs["hybrid.pvSection"]])
    assert steps > 0 and open_ == 1
