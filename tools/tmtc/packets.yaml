# The one definition of every Topspin packet and parameter (issue 16).
# tools/tmtc/gen.py turns it into include/topspin/pus_gen.h + src/pus/pus_table.c (flight tables),
# ground/yamcs/src/main/yamcs/mdb/topspin.xml (XTCE for Yamcs) and the tables of docs/ground.md;
# tools/topspin_tm.py decodes downlinks with it. `gen.py --check` (test_tmtc_gen.py) fails when a
# generated file is not up to date.
#
# TM: every packet the flight code pushes with ts_tm_push(type, subtype) has one entry here;
# ts_tm_push refuses any other. The packet is a CCSDS space packet with a PUS-C TM secondary
# header; `service` = [type, subtype] of PUS; `id` is the 16-bit structure ID (ST[03,25]) or
# event definition ID (ST[05,x]) that starts the source data; `params` are the fields after it,
# big-endian. Types: u8 u16 u32 i8 i64 f32 f64, `cuc` (time, CUC 4+3 as in the header: 7 bytes;
# XTCE: NAME_coarse u32 + NAME_fine 24 bits), `bytes` (the rest of the packet).
# TC: mission telecommands are PUS private service 128, subtype = low byte of the opcode, APID
# of the application (family = opcode >> 8); standard services are on the executive's APID.

mission:
  name: topspin
  cuc: {coarse: 4, fine: 3, epoch: TAI 1958-01-01, pfield: 0x2F}
  tc_apid_families: {0x010: 0x00, 0x020: 0x02, 0x030: 0x03, 0x040: 0x04, 0x050: 0x05, 0x060: 0x06}

tm:
  - {name: exec_hk, type: 0x01, subtype: 0, apid: 0x011, service: [3, 25], id: 1,
     doc: executive housekeeping (every hk interval, default 1 s),
     params: [[frame, u32], [mode, u8], [ttq_count, u8], [mode_transitions, u32],
              [tc_accepted, u32], [tc_rejected, u32], [ttq_executed, u32], [ttq_refused, u32],
              [task_errors, u32], [tm_dropped, u32], [time_errors, u32]]}
  - {name: mode_event, type: 0x02, subtype: 0, apid: 0x012, service: [5, 1], id: 1,
     doc: mode transition (informative event),
     params: [[mode_from, u8], [mode_to, u8], [mode_reason, u16]]}
  - {name: tc_refused_event, type: 0x02, subtype: 1, apid: 0x012, service: [5, 2], id: 2,
     doc: a telecommand refused (low-severity anomaly event),
     params: [[refused_opcode, u16], [refused_status, u8]]}
  - {name: acc_ok, type: 0x03, subtype: 1, apid: 0x010, service: [1, 1],
     doc: TC acceptance success, params: [[req_packet_id, u16], [req_seq_ctrl, u16]]}
  - {name: acc_fail, type: 0x03, subtype: 2, apid: 0x010, service: [1, 2],
     doc: TC acceptance failure (nothing applied),
     params: [[req_packet_id, u16], [req_seq_ctrl, u16], [failure_code, u16]]}
  - {name: start_ok, type: 0x03, subtype: 3, apid: 0x010, service: [1, 3],
     doc: TC execution started, params: [[req_packet_id, u16], [req_seq_ctrl, u16]]}
  - {name: done_ok, type: 0x03, subtype: 7, apid: 0x010, service: [1, 7],
     doc: TC execution completed, params: [[req_packet_id, u16], [req_seq_ctrl, u16]]}
  - {name: done_fail, type: 0x03, subtype: 8, apid: 0x010, service: [1, 8],
     doc: TC execution failed (the handler refused it; nothing applied),
     params: [[req_packet_id, u16], [req_seq_ctrl, u16], [failure_code, u16], [fail_opcode, u16]]}
  - {name: alive, type: 0x04, subtype: 2, apid: 0x010, service: [17, 2],
     doc: are-you-alive connection test report, params: []}
  - {name: param_report, type: 0x05, subtype: 2, apid: 0x010, service: [20, 2],
     doc: "ST[20] parameter value report, one per requested parameter (N = 1; value in the parameter's unit)",
     params: [[param_n, u8], [param_id, u16], [param_value, f64]]}
  - {name: param_report_u8, type: 0x05, subtype: 3, apid: 0x010, service: [20, 2],
     doc: "ST[20] parameter value report of a u8 / bool / enum parameter (N = 1)",
     params: [[param_n, u8], [param_id, u16], [param_value_u8, u8]]}
  - {name: sched_detail, type: 0x06, subtype: 10, apid: 0x010, service: [11, 10],
     doc: "ST[11] time-based schedule detail report, one per queued activity in release order (N = 1): release time (onboard TT us), request ID, the activity's service/subtype and application data length",
     params: [[sched_n, u8], [sched_release_t_us, i64], [sched_req_packet_id, u16],
              [sched_req_seq_ctrl, u16], [sched_service, u8], [sched_subtype, u8],
              [sched_data_len, u8]]}
  - {name: sched_summary, type: 0x06, subtype: 13, apid: 0x010, service: [11, 13],
     doc: "ST[11] time-based schedule summary report, one per queued activity in release order (N = 1): release time (CUC 4+3) and request ID",
     params: [[sched_sum_n, u8], [sched_sum_release, cuc], [sched_sum_req_packet_id, u16],
              [sched_sum_req_seq_ctrl, u16]]}
  - {name: demo_summary, type: 0x08, subtype: 1, apid: 0x081, service: [3, 25], id: 20,
     doc: demo application summary,
     params: [[ds_q0, f64], [ds_q1, f64], [ds_q2, f64], [ds_q3, f64], [demo_phase_rad, f64],
              [demo_spin_steps, u32], [demo_slow_steps, u32], [demo_mode, u8]]}
  - {name: busloop_report, type: 0x08, subtype: 2, apid: 0x081, service: [3, 25], id: 21,
     doc: bus-loop B-dot report,
     params: [[bdot_x_nTps, f64], [bdot_y_nTps, f64], [bdot_z_nTps, f64], [m_x_Am2, f64],
              [m_y_Am2, f64], [m_z_Am2, f64], [bl_steps, u32], [bl_mag_invalid, u32],
              [busloop_mode, u8]]}
  - {name: orbit_state, type: 0x20, subtype: 1, apid: 0x021, service: [3, 25], id: 30,
     doc: onboard orbit state,
     params: [[orbit_status, u8], [orbit_flags, u8], [orb_r_x_km, f64], [orb_r_y_km, f64],
              [orb_r_z_km, f64], [orb_v_x_kmps, f64], [orb_v_y_kmps, f64], [orb_v_z_kmps, f64],
              [orbit_steps_hk, u32], [orbit_monitor_trips, u32], [orbit_err_est_km, f32]]}
  - {name: tos_window, type: 0x30, subtype: 1, apid: 0x031, service: [3, 25], id: 40,
     doc: TOS window report (fit, solution and the next three TS instants),
     params: [[tos_t_ref_us, i64], [tos_a0, f64], [tos_a1, f64], [tos_a2, f64], [tos_a3, f64],
              [tos_a4, f64], [tos_b0, f64], [tos_b1, f64], [tos_b2, f64], [tos_b3, f64],
              [tos_b4, f64], [tos_w1_radps, f64], [tos_cw1_radps, f64], [tos_lb_x, f64],
              [tos_lb_y, f64], [tos_lb_z, f64], [tos_l0r_x, f64], [tos_l0r_y, f64], [tos_l0r_z, f64],
              [tos_ts0_us, i64], [tos_ts1_us, i64], [tos_ts2_us, i64], [tos_x0, f64],
              [tos_x1, f64], [tos_resid_f32, f32], [tos_cond, f32], [tos_n, u16],
              [tos_flags_w, u32], [tos_active_alg, u8], [tos_mode, u8]]}
  - {name: tos_pulse, type: 0x30, subtype: 2, apid: 0x031, service: [5, 1], id: 41,
     doc: "TS (top-of-spin) pulse: the instant the platform timer fired (CUC 4+3), the pulse count, whether the estimator was locked when it armed the pulse and whether it was extrapolating (informative event, one per pulse)",
     params: [[tos_pulse_time, cuc], [tos_pulse_count, u32], [tos_pulse_locked, u8],
              [tos_pulse_extrap, u8]]}
  - {name: scd_hk, type: 0x40, subtype: 1, apid: 0x041, service: [3, 25], id: 50,
     doc: SCD spin-rate and coil housekeeping,
     params: [[scd_rate_dss_rpm_f, f32], [scd_rate_toggle_rpm_f, f32], [scd_rate_gyro_rpm_f, f32],
              [scd_b_ctrl_mG_f, f32], [scd_sun_aspect_deg_f, f32], [scd_valid_bits, u8],
              [scd_auto_mode_hk, u8], [scd_coil, u8], [scd_sw_polarity, u8],
              [scd_mnv_polarity, u8], [scd_mnv_id_hk, u16], [scd_mnv_left, u8],
              [scd_segments_done, u32], [scd_activations, u32]]}
  - {name: scd_mnv_event, type: 0x40, subtype: 2, apid: 0x041, service: [5, 2], id: 53,
     doc: SCD closed-loop precession stopped or refused (reason 2 reached / 3 sun-aspect guard / 5 refused; app_scd.h),
     params: [[scd_mnv_reason, u8], [scd_mnv_saa_est_deg, f32], [scd_mnv_err_est_deg, f32]]}
  - {name: rosat_rate_switch, type: 0x50, subtype: 1, apid: 0x052, service: [5, 1], id: 51,
     doc: ROSAT rate source switch (event),
     params: [[rate_from, u8], [rate_to, u8], [rate_reason, u8], [rate_t_us, i64]]}
  - {name: rosat_fdir_event, type: 0x50, subtype: 3, apid: 0x052, service: [5, 2], id: 54,
     doc: "ROSAT sensor FDIR flag raised (rosat_fdir.h bit: 1 mag dead, 2 mag stuck, 4 mag clamped, 8 mag off-model, 16 sun dead, 32 gyro excluded, 64 gyro invalid)",
     params: [[fdir_flag, u8], [fdir_flags, u8], [fdir_gyro_failed, u8], [fdir_t_us, i64]]}
  - {name: rosat_hk, type: 0x50, subtype: 2, apid: 0x051, service: [3, 25], id: 52,
     doc: ROSAT attitude housekeeping,
     params: [[ros_q0, f64], [ros_q1, f64], [ros_q2, f64], [ros_q3, f64], [ros_w_x, f64],
              [ros_w_y, f64], [ros_w_z, f64], [ros_drift0, f32], [ros_drift1, f32],
              [ros_switches, u32], [ros_src, u8], [ros_flags, u8], [ros_mode, u8],
              [ros_errors, u8]]}
  - {name: ggacs_phase_event, type: 0x60, subtype: 1, apid: 0x062, service: [5, 1], id: 61,
     doc: USSP phase transition (event),
     params: [[phase_from, u8], [phase_to, u8], [phase_reason, u16], [phase_retries, u8]]}
  - {name: ggacs_status, type: 0x60, subtype: 2, apid: 0x061, service: [3, 25], id: 62,
     doc: USSP sequencer status,
     params: [[gg_phase, u8], [gg_lib_window_deg, f32], [gg_lib_bound_deg, f32],
              [gg_pole_angle_deg, f32], [gg_mag_rate_dps, f32], [gg_mag_angle_deg, f32],
              [gg_earth_pointing, u8], [gg_devices, u8]]}

# Application housekeeping: each application's telemetry fields (the columns of fsw.csv after
# t_us, in order) as one ST[03,25] report of f64 values, generated by the executive every
# `app_hk` interval (default 1 s). Parameter names: the field name with '.' -> '_'.
# test_tmtc_gen.py checks each list against the application's own field list.
app_hk:
  - {app: interball, type: 0x09, subtype: 1, apid: 0x091, id: 10,
     fields: [exec.mode, tos.gamma_rad, tos.omega1_radps, tos.phase_sigma_deg, tos.flags,
              tos.locked, tos.extrapolating, tos.alg, tos.alg2_solution, tos.pulse_armed,
              tos.pulse_t_us, tos.window_done, tos.l_fit_valid, tos.l_fresh, tos.l_body_x,
              tos.l_body_y, tos.l_body_z, tos.l_known, tos.l0_x, tos.l0_y, tos.l0_z, tos.resid_rad,
              tos.n_samples, tos.windows_ok, tos.windows_refused, tos.windows_short,
              tos.hist_rejects, tos.reacq, tos.pulses, tos.status, orbit.valid, orbit.r_x_km,
              orbit.r_y_km, orbit.r_z_km, orbit.steps]}
  - {app: scd, type: 0x09, subtype: 2, apid: 0x092, id: 11,
     fields: [scd.rate_dss_rpm, scd.rate_dss_valid, scd.rate_toggle_rpm, scd.rate_toggle_valid,
              scd.rate_mag_rpm, scd.rate_mag_valid, scd.rate_mag_reason, scd.aliasing,
              scd.sun_aspect_deg, scd.auto_mode, scd.coil_enabled, scd.coil_inhibited,
              scd.coil_select, scd.plane_polarity, scd.b_ctrl_mG, scd.bias_x_mG, scd.bias_y_mG,
              scd.axial_polarity, scd.mnv_active, scd.mnv_pending, scd.mnv_id]}
  - {app: rosat, type: 0x09, subtype: 3, apid: 0x093, id: 12,
     fields: [exec.mode, rosat.q0, rosat.q1, rosat.q2, rosat.q3, rosat.w_x_radps, rosat.w_y_radps,
              rosat.w_z_radps, rosat.rate_src, rosat.rate_switches, rosat.magrate_new,
              rosat.magrate_t_s, rosat.w_perp_x_radps, rosat.w_perp_y_radps, rosat.w_perp_z_radps,
              rosat.unobservable, rosat.obs_metric, rosat.in_shadow, rosat.unloading,
              rosat.coils_on, rosat.att_residual_deg, rosat.att_updates, rosat.drift0_dps,
              rosat.drift1_dps, rosat.ctrl_err_deg, rosat.star_gate_ok, rosat.status_errors,
              rosat.fdir_flags, rosat.fdir_gyro_failed, rosat.fdir_events, rosat.fdir_mag_refused,
              rosat.fdir_resid0_dps, rosat.fdir_resid1_dps]}
  - {app: ussp, type: 0x09, subtype: 4, apid: 0x094, id: 13,
     fields: [ggacs.phase, ggacs.lib_window_deg, ggacs.lib_bound_deg, ggacs.pole_angle_deg,
              ggacs.mag_rate_dps, ggacs.mag_angle_deg, ggacs.earth_pointing, ggacs.float_caged,
              ggacs.spring_on, ggacs.boom_deploy, ggacs.retries, ggacs.transitions]}
  - {app: demo, type: 0x09, subtype: 5, apid: 0x095, id: 14,
     fields: [exec.mode, demo.q0, demo.q1, demo.q2, demo.q3, demo.phase_rad, demo.tm_packets]}
  - {app: busloop, type: 0x09, subtype: 6, apid: 0x096, id: 15,
     fields: [exec.mode, busloop.bdot_x_nTps, busloop.bdot_y_nTps, busloop.bdot_z_nTps,
              busloop.m_x_Am2, busloop.m_y_Am2, busloop.m_z_Am2, busloop.steps, busloop.mag_invalid]}

# Telecommands. Standard services (executive APID 0x010) are handled by the packet layer
# (src/pus/pus.c); mission TCs (service 128) become executive opcodes (apid family << 8 | subtype)
# and go to the application's handler. `args` with `bytes` last are variable length.
tc:
  - {name: are_you_alive, apid: 0x010, service: [17, 1], args: []}
  - {name: hk_enable, apid: 0x010, service: [3, 5], args: [[hk_sid, u16]],
     doc: enable the periodic generation of report SID}
  - {name: hk_disable, apid: 0x010, service: [3, 6], args: [[hk_sid, u16]],
     doc: disable the periodic generation of report SID}
  - {name: hk_interval, apid: 0x010, service: [3, 31], args: [[hk_sid, u16], [hk_frames, u16]],
     doc: "collection interval of an executive-generated report (SID 1 or the application's), frames 1..600"}
  - {name: sched_enable, apid: 0x010, service: [11, 1], args: [], doc: enable the release of time-tagged TCs}
  - {name: sched_disable, apid: 0x010, service: [11, 2], args: [], doc: disable the release (queued TCs stay)}
  - {name: sched_reset, apid: 0x010, service: [11, 3], args: [], doc: delete every queued TC}
  - {name: sched_insert, apid: 0x010, service: [11, 4], args: [[release_time, cuc], [tc_packet, bytes]],
     doc: "insert one activity: release time (CUC 4+3) and a complete mission TC packet"}
  - {name: sched_delete, apid: 0x010, service: [11, 5],
     args: [[n, u8], [req_packet_id, u16], [req_seq_ctrl, u16], [more_ids, bytes]],
     doc: "delete N queued activities by request ID (packet ID, sequence control); all found or nothing deleted"}
  - {name: sched_list, apid: 0x010, service: [11, 16], args: [],
     doc: "report every queued activity (one ST[11,10] each, in release order)"}
  - {name: sched_summary_req, apid: 0x010, service: [11, 17], args: [],
     doc: "summary-report every queued activity (one ST[11,13] each, in release order)"}
  - {name: param_report_req, apid: 0x010, service: [20, 1], args: [[n, u8], [param_id, u16], [more_ids, bytes]],
     doc: "report N parameters (one ST[20,2] each); all IDs known or nothing reported"}
  - {name: param_set, apid: 0x010, service: [20, 3], min_data: 4,
     args: [[n, u8], [param_id, u16], [param_value, f64], [more_values, bytes]],
     doc: "set N parameters (ID u16, then the value in the parameter's type: f64, or u8 for u8/bool/enum; here the first as f64, param_set_NAME for each parameter's own type); all in range or nothing set"}
  - {name: exec_noop, apid: 0x010, service: [128, 1], args: []}
  - {name: exec_set_mode, apid: 0x010, service: [128, 2], args: [[mode, u8]]}
  - {name: exec_ttq_clear, apid: 0x010, service: [128, 3], args: []}
  - {name: orbit_uplink, apid: 0x020, service: [128, 1],
     args: [[epoch_us, i64], [r_x_km, f64], [r_y_km, f64], [r_z_km, f64], [v_x_kmps, f64], [v_y_kmps, f64], [v_z_kmps, f64]]}
  - {name: tos_set_orbit, apid: 0x030, service: [128, 1],
     args: [[epoch_us, i64], [r_x_km, f64], [r_y_km, f64], [r_z_km, f64], [v_x_kmps, f64], [v_y_kmps, f64], [v_z_kmps, f64]]}
  - {name: tos_set_l0, apid: 0x030, service: [128, 2], args: [[l0_x, f64], [l0_y, f64], [l0_z, f64]]}
  - {name: tos_set_c, apid: 0x030, service: [128, 3], args: [[c, f64]]}
  - {name: tos_set_phase_rate, apid: 0x030, service: [128, 4], args: [[t_us, i64], [gamma_rad, f64], [omega1_radps, f64]]}
  - {name: tos_set_ts, apid: 0x030, service: [128, 5], args: [[t_ts_us, i64], [period_s, f64]]}
  - {name: tos_set_mode, apid: 0x030, service: [128, 6], args: [[tos_mode, u8]]}
  - {name: tos_set_step, apid: 0x030, service: [128, 7], args: [[step_s, f64]]}
  - {name: scd_set_mode, apid: 0x040, service: [128, 1], args: [[auto_mode, u8]]}
  - {name: scd_select_coil, apid: 0x040, service: [128, 2], args: [[coil, u8]]}
  - {name: scd_set_rate_limits, apid: 0x040, service: [128, 3], args: [[on_below_rpm, f32], [off_above_rpm, f32]]}
  - {name: scd_set_gate, apid: 0x040, service: [128, 4], args: [[b_on_mG, f32], [b_off_mG, f32]]}
  - {name: scd_mnv_segment, apid: 0x040, service: [128, 16], args: [[mnv_id, u16], [polarity, i8], [duration_s, u32]]}
  - {name: scd_mnv_abort, apid: 0x040, service: [128, 17], args: []}
  - {name: scd_mnv_block, apid: 0x040, service: [128, 18], args: [[mnv_id, u16], [n, u8], [segments, bytes]]}
  - {name: rosat_gyro_mask, apid: 0x050, service: [128, 1], args: [[gyro_mask, u8]]}
  - {name: rosat_set_att, apid: 0x050, service: [128, 2], args: [[q0, f64], [q1, f64], [q2, f64], [q3, f64]]}
  - {name: rosat_set_target, apid: 0x050, service: [128, 3], args: [[q0, f64], [q1, f64], [q2, f64], [q3, f64]]}
  - {name: rosat_unload_shadow, apid: 0x050, service: [128, 4], args: [[inhibit, u8]]}
  - {name: rosat_update_limit, apid: 0x050, service: [128, 5], args: [[limit_rad, f64]]}
  - {name: ussp_next, apid: 0x060, service: [128, 1], args: []}
  - {name: ussp_set_phase, apid: 0x060, service: [128, 2], args: [[phase, u8]]}
  - {name: ussp_autonomy, apid: 0x060, service: [128, 3], args: [[resume, u8]]}
  - {name: ussp_spring, apid: 0x060, service: [128, 4], args: [[spring_on, u8]]}
  - {name: ussp_deploy, apid: 0x060, service: [128, 5], args: []}
  - {name: ussp_cage, apid: 0x060, service: [128, 6], args: [[caged, u8]]}
  - {name: ussp_release, apid: 0x060, service: [128, 7], args: []}

# ST[20] on-board parameter management: the tunable parameters of each application (its
# configuration, read by its modules every step, so a new value acts from the next frame).
# `name` is the [fsw] scenario key (<module>.<key>) of the same setting. `type` is the value's
# type on the wire ([20,2] value, [20,3] entry after the ID): f64 (default; in `unit`, stored as
# field * `scale`, e.g. deg -> rad), u8 (an integer), bool (u8 0/1) or enum (u8, `values`: label
# -> number, contiguous); `store` is the C type of the member (f64, u8, u32 or bool; default f64
# for f64, u8 for u8, bool for bool; the generated C checks its size). [20,3] refuses a value that
# is not finite, not an integer for the integer types, or outside [min, max] (ST[01,8] code
# 0x0203; bool: 0 .. 1, enum: its values), an ID the running application does not have (0x0202),
# N = 0 or data that is not N whole entries (0x0201), and then sets nothing. `field` is the
# member of the application's state struct (param_structs).
param_structs:
  interball: [ts_interball_app_t, app_interball.h]
  scd: [ts_scd_app_t, app_scd.h]
  rosat: [ts_rosat_app_t, app_rosat.h]
parameters:
  - {id: 1, name: tos.c_ratio, app: interball, field: cfg.c_ratio, unit: "1", min: 1.0e-6, max: 2.0,
     doc: "C = c_ratio * omega1 of the spin model (ts_tos_config_check range)"}
  - {id: 2, name: tos.extrap_s, app: interball, field: cfg.extrap_s, unit: s, min: 0.0, max: 7200.0,
     doc: "pulses extrapolated at most this long after the last good window"}
  - {id: 3, name: tos.shadow_extrap_s, app: interball, field: cfg.shadow_extrap_s, unit: s, min: 0.0, max: 7200.0,
     doc: "extrapolation limit in the Earth's shadow"}
  - {id: 4, name: tos.max_resid_deg, app: interball, field: cfg.max_resid_rad, unit: deg, scale: deg2rad,
     min: 0.0, max: 57.0, doc: "window fit residual limit (config check: 0 .. 1 rad)"}
  - {id: 5, name: tos.outlier_deg, app: interball, field: cfg.outlier_rad, unit: deg, scale: deg2rad,
     min: 0.01, max: 180.0, doc: "sample outlier threshold (config check: 1e-4 rad .. pi)"}
  - {id: 6, name: tos.reject_sigma, app: interball, field: cfg.reject_sigma, unit: "1", min: 1.0, max: 100.0,
     doc: "history rejection threshold in sigma"}
  - {id: 7, name: tos.max_phase_unc_deg, app: interball, field: cfg.max_phase_unc_rad, unit: deg,
     scale: deg2rad, min: 0.001, max: 180.0, doc: "phase uncertainty above which no pulse is armed"}
  - {id: 8, name: tos.harmonics, app: interball, field: cfg.harmonics, type: enum, store: u32,
     values: {none: 0, spin: 1, nutation: 2, spin_nutation: 3}, unit: "", min: 0, max: 3,
     doc: "harmonic terms of the window fit (TS_TOS_HARM_* bits; config check: 0 .. 3)"}
  - {id: 9, name: tos.use_codes, app: interball, field: use_codes, type: bool, unit: "", min: 0, max: 1,
     doc: "decode the sun sensor's K1/K2 codes onboard (0: take the pool's unit vector)"}
  - {id: 20, name: spincoil.mag_min_perp_ratio, app: scd, field: gyro_cfg.min_perp_ratio, unit: "1",
     min: 0.0, max: 0.99, doc: "magnetometer gyro: spin-plane field / |B| below which the window is cleared"}
  - {id: 21, name: spincoil.m_s_Am2, app: scd, field: sw_cfg.m_s_Am2, unit: A m^2, min: 0.1, max: 100.0,
     doc: "spin-plane coil dipole"}
  - {id: 22, name: spincoil.m_c_Am2, app: scd, field: mnv_cfg.m_c_Am2, unit: A m^2, min: 0.1, max: 100.0,
     doc: "axial (precession) coil dipole"}
  - {id: 23, name: spincoil.lead, app: scd, field: sw_cfg.lead, type: bool, unit: "", min: 0, max: 1,
     doc: "half-sample lead compensation of the spin-plane coil switching"}
  - {id: 40, name: rosat.update_limit_deg, app: rosat, field: att_cfg.update_limit_rad, unit: deg,
     scale: deg2rad, min: 0.0, max: 11.45, doc: "star update limit (TC rosat_update_limit: 0 .. 0.2 rad)"}
  - {id: 41, name: rosat.kp, app: rosat, field: ctrl_cfg.kp_Nm_per_rad, unit: N m/rad, min: 0.0, max: 100.0,
     doc: "attitude controller proportional gain"}
  - {id: 42, name: rosat.kd, app: rosat, field: ctrl_cfg.kd_Nms_per_rad, unit: N m s/rad, min: 0.0,
     max: 10000.0, doc: "attitude controller derivative gain"}
  - {id: 43, name: rosat.unload_gain, app: rosat, field: ctrl_cfg.unload_gain_per_s, unit: 1/s, min: 0.0,
     max: 1.0, doc: "wheel momentum unloading gain"}
  - {id: 44, name: rosat.unload_inhibit_shadow, app: rosat, field: ctrl_cfg.inhibit_in_shadow, type: bool,
     unit: "", min: 0, max: 1, doc: "wheel unloading inhibited in the Earth's shadow (TC rosat_unload_shadow)"}
  - {id: 45, name: rosat.euler_coil_torque, app: rosat, field: cfg.euler_coil_torque, type: bool, unit: "",
     min: 0, max: 1, doc: "the coil torque in the Euler prior of the attitude estimator (not as flown)"}
  - {id: 46, name: refs.field_degree, app: rosat, field: cfg.field_degree, type: u8, store: u32, unit: "",
     min: 0, max: 13, doc: "onboard IGRF degree when the pool has no field (0: none; parameter check 0 .. 13)"}
