// The wake behind a cylinder (scenes/smoke_past_cylinder.toml): the shedding frequency from a
// probe's signal and the Strouhal number St = f D / U it gives (the bench part writes this).
#pragma once
