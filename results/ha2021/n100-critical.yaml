model: exact
critical_velocity: 35.76023431516011
snap_velocity: 34
velocity_margin: 1.0517715975047093
