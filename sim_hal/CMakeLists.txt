# sim_hal/: the ODE-simulated plant behind the HAL interface (arrives with the simulation issue).
