<?xml version="1.0" ?>
<!--
This file was generated with Yamcs PyMDB.
See https://docs.yamcs.org/pymdb/
-->
<SpaceSystem xmlns="http://www.omg.org/spec/XTCE/20180204" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.omg.org/spec/XTCE/20180204 https://www.omg.org/spec/XTCE/20180204/SpaceSystem.xsd" name="topspin">
  <TelemetryMetaData>
    <ParameterTypeSet>
      <FloatParameterType name="bdot_x_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="bdot_y_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="bdot_z_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="bl_mag_invalid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="bl_steps" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="busloop_bdot_x_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_bdot_y_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_bdot_z_nTps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_m_x_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_m_y_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_m_z_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="busloop_mag_invalid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="busloop_mode" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="busloop_steps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <AggregateParameterType name="ccsds_packet_id">
        <MemberList>
          <Member name="version" typeRef="ccsds_packet_id__version"/>
          <Member name="type" typeRef="ccsds_packet_id__type">
            <LongDescription>
Used to distinguish telemetry (or reporting) packets from
telecommand (or requesting) packets.

Note that some systems, notably the International Space System,
use a different convention where 0=core and 1=payload.
</LongDescription>
          </Member>
          <Member name="secondary_header" typeRef="ccsds_packet_id__secondary_header"/>
          <Member name="apid" typeRef="ccsds_packet_id__apid"/>
        </MemberList>
      </AggregateParameterType>
      <IntegerParameterType name="ccsds_packet_id__version" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="3" encoding="unsigned"/>
      </IntegerParameterType>
      <EnumeratedParameterType name="ccsds_packet_id__type">
        <IntegerDataEncoding sizeInBits="1" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="0" label="TM"/>
          <Enumeration value="1" label="TC"/>
        </EnumerationList>
      </EnumeratedParameterType>
      <BooleanParameterType name="ccsds_packet_id__secondary_header" zeroStringValue="Not Present" oneStringValue="Present">
        <IntegerDataEncoding sizeInBits="1" encoding="unsigned"/>
      </BooleanParameterType>
      <IntegerParameterType name="ccsds_packet_id__apid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="11" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="ccsds_packet_length" signed="false" sizeInBits="32">
        <UnitSet>
          <Unit form="calibrated">Octets</Unit>
        </UnitSet>
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <AggregateParameterType name="ccsds_packet_sequence">
        <MemberList>
          <Member name="group_flags" typeRef="ccsds_packet_sequence__group_flags"/>
          <Member name="source_sequence_count" typeRef="ccsds_packet_sequence__source_sequence_count"/>
        </MemberList>
      </AggregateParameterType>
      <EnumeratedParameterType name="ccsds_packet_sequence__group_flags">
        <IntegerDataEncoding sizeInBits="2" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="0" label="Continuation"/>
          <Enumeration value="1" label="First"/>
          <Enumeration value="2" label="Last"/>
          <Enumeration value="3" label="Standalone"/>
        </EnumerationList>
      </EnumeratedParameterType>
      <IntegerParameterType name="ccsds_packet_sequence__source_sequence_count" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="14" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="demo_mode" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="demo_phase_rad" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="demo_q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="demo_q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="demo_q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="demo_q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="demo_slow_steps" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="demo_spin_steps" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="demo_tm_packets" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ds_q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ds_q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ds_q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ds_q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="exec_mode" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="fail_opcode" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="failure_code" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="fdir_flag" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="fdir_flags" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="fdir_gyro_failed" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="fdir_t_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="frame" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="gg_devices" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="gg_earth_pointing" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="gg_lib_bound_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="gg_lib_window_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="gg_mag_angle_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="gg_mag_rate_dps" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="gg_phase" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="gg_pole_angle_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_boom_deploy" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_earth_pointing" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_float_caged" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_lib_bound_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_lib_window_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_mag_angle_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_mag_rate_dps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_phase" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_pole_angle_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_retries" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_spring_on" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ggacs_transitions" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="m_x_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="m_y_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="m_z_Am2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="mode" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="mode_from" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="mode_reason" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="mode_to" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="mode_transitions" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="orb_r_x_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orb_r_y_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orb_r_z_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orb_v_x_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orb_v_y_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orb_v_z_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orbit_err_est_km" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="orbit_flags" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="orbit_monitor_trips" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="orbit_r_x_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orbit_r_y_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="orbit_r_z_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="orbit_status" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="orbit_steps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="orbit_steps_hk" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="orbit_valid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="param_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="param_n" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="param_value" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="param_value_u8" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="phase_from" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="phase_reason" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="phase_retries" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="phase_to" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_cuc_coarse" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_cuc_fine" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="24" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_destination_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_msg_counter" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_service" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_subtype" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_time_ref_status" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="4" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="pus_version" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="4" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="rate_from" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="rate_reason" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="rate_t_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="rate_to" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="refused_opcode" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="refused_status" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="req_packet_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="req_seq_ctrl" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="ros_drift0" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_drift1" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="ros_errors" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ros_flags" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ros_mode" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="ros_q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="ros_src" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ros_switches" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="ros_w_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_w_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="ros_w_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_att_residual_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_att_updates" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_coils_on" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_ctrl_err_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_drift0_dps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_drift1_dps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_events" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_flags" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_gyro_failed" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_mag_refused" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_resid0_dps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_fdir_resid1_dps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_in_shadow" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_magrate_new" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_magrate_t_s" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_obs_metric" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_rate_src" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_rate_switches" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_star_gate_ok" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_status_errors" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_unloading" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_unobservable" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_perp_x_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_perp_y_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_perp_z_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_x_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_y_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="rosat_w_z_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_activations" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_aliasing" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_auto_mode" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_auto_mode_hk" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_axial_polarity" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_b_ctrl_mG" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_b_ctrl_mG_f" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_bias_x_mG" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_bias_y_mG" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_coil" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_coil_enabled" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_coil_inhibited" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_coil_select" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_mnv_active" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_mnv_err_est_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_mnv_id" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_mnv_id_hk" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="scd_mnv_left" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_mnv_pending" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_mnv_polarity" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="scd_mnv_reason" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_mnv_saa_est_deg" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_plane_polarity" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_dss_rpm" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_dss_rpm_f" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_dss_valid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_gyro_rpm_f" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_mag_reason" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_mag_rpm" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_mag_valid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_toggle_rpm" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_toggle_rpm_f" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_rate_toggle_valid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_segments_done" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="scd_sun_aspect_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="scd_sun_aspect_deg_f" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="scd_sw_polarity" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="scd_valid_bits" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_data_len" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_n" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_release_t_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_req_packet_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_req_seq_ctrl" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_service" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_subtype" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_sum_n" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_sum_release_coarse" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_sum_release_fine" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="24" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_sum_req_packet_id" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="sched_sum_req_seq_ctrl" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="task_errors" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tc_accepted" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tc_rejected" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="time_errors" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tm_dropped" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_a0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_a1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_a2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_a3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_a4" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_active_alg" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_alg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_alg2_solution" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_b0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_b1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_b2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_b3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_b4" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_cond" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_cw1_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_extrapolating" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_flags" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_flags_w" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_gamma_rad" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_hist_rejects" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0r_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0r_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l0r_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_body_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_body_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_body_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_fit_valid" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_fresh" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_l_known" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_lb_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_lb_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_lb_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_locked" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_mode" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_n" signed="false" sizeInBits="16">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_n_samples" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_omega1_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_phase_sigma_deg" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_pulse_armed" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_pulse_count" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_pulse_extrap" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_pulse_locked" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_pulse_t_us" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_pulse_time_coarse" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_pulse_time_fine" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="24" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_pulses" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_reacq" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_resid_f32" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_resid_rad" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_status" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="tos_t_ref_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_ts0_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_ts1_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="tos_ts2_us" signed="true" sizeInBits="64">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <FloatParameterType name="tos_w1_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_window_done" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_windows_ok" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_windows_refused" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_windows_short" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_x0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <FloatParameterType name="tos_x1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatParameterType>
      <IntegerParameterType name="ttq_count" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerParameterType>
      <IntegerParameterType name="ttq_executed" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
      <IntegerParameterType name="ttq_refused" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerParameterType>
    </ParameterTypeSet>
    <ParameterSet>
      <Parameter name="bdot_x_nTps" parameterTypeRef="bdot_x_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="bdot_y_nTps" parameterTypeRef="bdot_y_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="bdot_z_nTps" parameterTypeRef="bdot_z_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="bl_mag_invalid" parameterTypeRef="bl_mag_invalid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="bl_steps" parameterTypeRef="bl_steps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_bdot_x_nTps" parameterTypeRef="busloop_bdot_x_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_bdot_y_nTps" parameterTypeRef="busloop_bdot_y_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_bdot_z_nTps" parameterTypeRef="busloop_bdot_z_nTps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_m_x_Am2" parameterTypeRef="busloop_m_x_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_m_y_Am2" parameterTypeRef="busloop_m_y_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_m_z_Am2" parameterTypeRef="busloop_m_z_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_mag_invalid" parameterTypeRef="busloop_mag_invalid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_mode" parameterTypeRef="busloop_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="busloop_steps" parameterTypeRef="busloop_steps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ccsds_packet_id" parameterTypeRef="ccsds_packet_id" shortDescription="First word of the primary CCSDS header">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ccsds_packet_length" parameterTypeRef="ccsds_packet_length">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ccsds_packet_sequence" parameterTypeRef="ccsds_packet_sequence" shortDescription="Second word of the primary CCSDS header">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_mode" parameterTypeRef="demo_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_phase_rad" parameterTypeRef="demo_phase_rad">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_q0" parameterTypeRef="demo_q0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_q1" parameterTypeRef="demo_q1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_q2" parameterTypeRef="demo_q2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_q3" parameterTypeRef="demo_q3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_slow_steps" parameterTypeRef="demo_slow_steps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_spin_steps" parameterTypeRef="demo_spin_steps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="demo_tm_packets" parameterTypeRef="demo_tm_packets">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ds_q0" parameterTypeRef="ds_q0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ds_q1" parameterTypeRef="ds_q1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ds_q2" parameterTypeRef="ds_q2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ds_q3" parameterTypeRef="ds_q3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="exec_mode" parameterTypeRef="exec_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="fail_opcode" parameterTypeRef="fail_opcode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="failure_code" parameterTypeRef="failure_code">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="fdir_flag" parameterTypeRef="fdir_flag">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="fdir_flags" parameterTypeRef="fdir_flags">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="fdir_gyro_failed" parameterTypeRef="fdir_gyro_failed">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="fdir_t_us" parameterTypeRef="fdir_t_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="frame" parameterTypeRef="frame">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_devices" parameterTypeRef="gg_devices">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_earth_pointing" parameterTypeRef="gg_earth_pointing">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_lib_bound_deg" parameterTypeRef="gg_lib_bound_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_lib_window_deg" parameterTypeRef="gg_lib_window_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_mag_angle_deg" parameterTypeRef="gg_mag_angle_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_mag_rate_dps" parameterTypeRef="gg_mag_rate_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_phase" parameterTypeRef="gg_phase">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="gg_pole_angle_deg" parameterTypeRef="gg_pole_angle_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_boom_deploy" parameterTypeRef="ggacs_boom_deploy">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_earth_pointing" parameterTypeRef="ggacs_earth_pointing">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_float_caged" parameterTypeRef="ggacs_float_caged">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_lib_bound_deg" parameterTypeRef="ggacs_lib_bound_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_lib_window_deg" parameterTypeRef="ggacs_lib_window_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_mag_angle_deg" parameterTypeRef="ggacs_mag_angle_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_mag_rate_dps" parameterTypeRef="ggacs_mag_rate_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_phase" parameterTypeRef="ggacs_phase">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_pole_angle_deg" parameterTypeRef="ggacs_pole_angle_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_retries" parameterTypeRef="ggacs_retries">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_spring_on" parameterTypeRef="ggacs_spring_on">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ggacs_transitions" parameterTypeRef="ggacs_transitions">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="m_x_Am2" parameterTypeRef="m_x_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="m_y_Am2" parameterTypeRef="m_y_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="m_z_Am2" parameterTypeRef="m_z_Am2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="mode" parameterTypeRef="mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="mode_from" parameterTypeRef="mode_from">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="mode_reason" parameterTypeRef="mode_reason">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="mode_to" parameterTypeRef="mode_to">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="mode_transitions" parameterTypeRef="mode_transitions">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_r_x_km" parameterTypeRef="orb_r_x_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_r_y_km" parameterTypeRef="orb_r_y_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_r_z_km" parameterTypeRef="orb_r_z_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_v_x_kmps" parameterTypeRef="orb_v_x_kmps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_v_y_kmps" parameterTypeRef="orb_v_y_kmps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orb_v_z_kmps" parameterTypeRef="orb_v_z_kmps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_err_est_km" parameterTypeRef="orbit_err_est_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_flags" parameterTypeRef="orbit_flags">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_monitor_trips" parameterTypeRef="orbit_monitor_trips">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_r_x_km" parameterTypeRef="orbit_r_x_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_r_y_km" parameterTypeRef="orbit_r_y_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_r_z_km" parameterTypeRef="orbit_r_z_km">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_status" parameterTypeRef="orbit_status">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_steps" parameterTypeRef="orbit_steps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_steps_hk" parameterTypeRef="orbit_steps_hk">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="orbit_valid" parameterTypeRef="orbit_valid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="param_id" parameterTypeRef="param_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="param_n" parameterTypeRef="param_n">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="param_value" parameterTypeRef="param_value">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="param_value_u8" parameterTypeRef="param_value_u8">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="phase_from" parameterTypeRef="phase_from">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="phase_reason" parameterTypeRef="phase_reason">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="phase_retries" parameterTypeRef="phase_retries">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="phase_to" parameterTypeRef="phase_to">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_cuc_coarse" parameterTypeRef="pus_cuc_coarse" shortDescription="TAI s since 1958">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_cuc_fine" parameterTypeRef="pus_cuc_fine" shortDescription="2^-24 s">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_destination_id" parameterTypeRef="pus_destination_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_id" parameterTypeRef="pus_id" shortDescription="ST[03,25] structure ID / ST[05] event ID">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_msg_counter" parameterTypeRef="pus_msg_counter">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_service" parameterTypeRef="pus_service">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_subtype" parameterTypeRef="pus_subtype">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_time_ref_status" parameterTypeRef="pus_time_ref_status">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="pus_version" parameterTypeRef="pus_version">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rate_from" parameterTypeRef="rate_from">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rate_reason" parameterTypeRef="rate_reason">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rate_t_us" parameterTypeRef="rate_t_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rate_to" parameterTypeRef="rate_to">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="refused_opcode" parameterTypeRef="refused_opcode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="refused_status" parameterTypeRef="refused_status">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="req_packet_id" parameterTypeRef="req_packet_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="req_seq_ctrl" parameterTypeRef="req_seq_ctrl">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_drift0" parameterTypeRef="ros_drift0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_drift1" parameterTypeRef="ros_drift1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_errors" parameterTypeRef="ros_errors">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_flags" parameterTypeRef="ros_flags">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_mode" parameterTypeRef="ros_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_q0" parameterTypeRef="ros_q0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_q1" parameterTypeRef="ros_q1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_q2" parameterTypeRef="ros_q2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_q3" parameterTypeRef="ros_q3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_src" parameterTypeRef="ros_src">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_switches" parameterTypeRef="ros_switches">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_w_x" parameterTypeRef="ros_w_x">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_w_y" parameterTypeRef="ros_w_y">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ros_w_z" parameterTypeRef="ros_w_z">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_att_residual_deg" parameterTypeRef="rosat_att_residual_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_att_updates" parameterTypeRef="rosat_att_updates">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_coils_on" parameterTypeRef="rosat_coils_on">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_ctrl_err_deg" parameterTypeRef="rosat_ctrl_err_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_drift0_dps" parameterTypeRef="rosat_drift0_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_drift1_dps" parameterTypeRef="rosat_drift1_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_events" parameterTypeRef="rosat_fdir_events">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_flags" parameterTypeRef="rosat_fdir_flags">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_gyro_failed" parameterTypeRef="rosat_fdir_gyro_failed">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_mag_refused" parameterTypeRef="rosat_fdir_mag_refused">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_resid0_dps" parameterTypeRef="rosat_fdir_resid0_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_fdir_resid1_dps" parameterTypeRef="rosat_fdir_resid1_dps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_in_shadow" parameterTypeRef="rosat_in_shadow">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_magrate_new" parameterTypeRef="rosat_magrate_new">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_magrate_t_s" parameterTypeRef="rosat_magrate_t_s">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_obs_metric" parameterTypeRef="rosat_obs_metric">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_q0" parameterTypeRef="rosat_q0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_q1" parameterTypeRef="rosat_q1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_q2" parameterTypeRef="rosat_q2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_q3" parameterTypeRef="rosat_q3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_rate_src" parameterTypeRef="rosat_rate_src">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_rate_switches" parameterTypeRef="rosat_rate_switches">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_star_gate_ok" parameterTypeRef="rosat_star_gate_ok">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_status_errors" parameterTypeRef="rosat_status_errors">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_unloading" parameterTypeRef="rosat_unloading">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_unobservable" parameterTypeRef="rosat_unobservable">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_perp_x_radps" parameterTypeRef="rosat_w_perp_x_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_perp_y_radps" parameterTypeRef="rosat_w_perp_y_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_perp_z_radps" parameterTypeRef="rosat_w_perp_z_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_x_radps" parameterTypeRef="rosat_w_x_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_y_radps" parameterTypeRef="rosat_w_y_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="rosat_w_z_radps" parameterTypeRef="rosat_w_z_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_activations" parameterTypeRef="scd_activations">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_aliasing" parameterTypeRef="scd_aliasing">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_auto_mode" parameterTypeRef="scd_auto_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_auto_mode_hk" parameterTypeRef="scd_auto_mode_hk">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_axial_polarity" parameterTypeRef="scd_axial_polarity">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_b_ctrl_mG" parameterTypeRef="scd_b_ctrl_mG">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_b_ctrl_mG_f" parameterTypeRef="scd_b_ctrl_mG_f">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_bias_x_mG" parameterTypeRef="scd_bias_x_mG">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_bias_y_mG" parameterTypeRef="scd_bias_y_mG">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_coil" parameterTypeRef="scd_coil">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_coil_enabled" parameterTypeRef="scd_coil_enabled">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_coil_inhibited" parameterTypeRef="scd_coil_inhibited">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_coil_select" parameterTypeRef="scd_coil_select">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_active" parameterTypeRef="scd_mnv_active">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_err_est_deg" parameterTypeRef="scd_mnv_err_est_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_id" parameterTypeRef="scd_mnv_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_id_hk" parameterTypeRef="scd_mnv_id_hk">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_left" parameterTypeRef="scd_mnv_left">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_pending" parameterTypeRef="scd_mnv_pending">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_polarity" parameterTypeRef="scd_mnv_polarity">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_reason" parameterTypeRef="scd_mnv_reason">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_mnv_saa_est_deg" parameterTypeRef="scd_mnv_saa_est_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_plane_polarity" parameterTypeRef="scd_plane_polarity">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_dss_rpm" parameterTypeRef="scd_rate_dss_rpm">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_dss_rpm_f" parameterTypeRef="scd_rate_dss_rpm_f">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_dss_valid" parameterTypeRef="scd_rate_dss_valid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_gyro_rpm_f" parameterTypeRef="scd_rate_gyro_rpm_f">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_mag_reason" parameterTypeRef="scd_rate_mag_reason">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_mag_rpm" parameterTypeRef="scd_rate_mag_rpm">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_mag_valid" parameterTypeRef="scd_rate_mag_valid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_toggle_rpm" parameterTypeRef="scd_rate_toggle_rpm">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_toggle_rpm_f" parameterTypeRef="scd_rate_toggle_rpm_f">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_rate_toggle_valid" parameterTypeRef="scd_rate_toggle_valid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_segments_done" parameterTypeRef="scd_segments_done">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_sun_aspect_deg" parameterTypeRef="scd_sun_aspect_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_sun_aspect_deg_f" parameterTypeRef="scd_sun_aspect_deg_f">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_sw_polarity" parameterTypeRef="scd_sw_polarity">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="scd_valid_bits" parameterTypeRef="scd_valid_bits">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_data_len" parameterTypeRef="sched_data_len">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_n" parameterTypeRef="sched_n">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_release_t_us" parameterTypeRef="sched_release_t_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_req_packet_id" parameterTypeRef="sched_req_packet_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_req_seq_ctrl" parameterTypeRef="sched_req_seq_ctrl">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_service" parameterTypeRef="sched_service">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_subtype" parameterTypeRef="sched_subtype">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_sum_n" parameterTypeRef="sched_sum_n">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_sum_release_coarse" parameterTypeRef="sched_sum_release_coarse" shortDescription="TAI s since 1958">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_sum_release_fine" parameterTypeRef="sched_sum_release_fine" shortDescription="2^-24 s">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_sum_req_packet_id" parameterTypeRef="sched_sum_req_packet_id">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="sched_sum_req_seq_ctrl" parameterTypeRef="sched_sum_req_seq_ctrl">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="task_errors" parameterTypeRef="task_errors">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tc_accepted" parameterTypeRef="tc_accepted">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tc_rejected" parameterTypeRef="tc_rejected">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="time_errors" parameterTypeRef="time_errors">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tm_dropped" parameterTypeRef="tm_dropped">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_a0" parameterTypeRef="tos_a0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_a1" parameterTypeRef="tos_a1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_a2" parameterTypeRef="tos_a2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_a3" parameterTypeRef="tos_a3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_a4" parameterTypeRef="tos_a4">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_active_alg" parameterTypeRef="tos_active_alg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_alg" parameterTypeRef="tos_alg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_alg2_solution" parameterTypeRef="tos_alg2_solution">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_b0" parameterTypeRef="tos_b0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_b1" parameterTypeRef="tos_b1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_b2" parameterTypeRef="tos_b2">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_b3" parameterTypeRef="tos_b3">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_b4" parameterTypeRef="tos_b4">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_cond" parameterTypeRef="tos_cond">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_cw1_radps" parameterTypeRef="tos_cw1_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_extrapolating" parameterTypeRef="tos_extrapolating">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_flags" parameterTypeRef="tos_flags">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_flags_w" parameterTypeRef="tos_flags_w">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_gamma_rad" parameterTypeRef="tos_gamma_rad">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_hist_rejects" parameterTypeRef="tos_hist_rejects">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0_x" parameterTypeRef="tos_l0_x">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0_y" parameterTypeRef="tos_l0_y">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0_z" parameterTypeRef="tos_l0_z">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0r_x" parameterTypeRef="tos_l0r_x">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0r_y" parameterTypeRef="tos_l0r_y">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l0r_z" parameterTypeRef="tos_l0r_z">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_body_x" parameterTypeRef="tos_l_body_x">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_body_y" parameterTypeRef="tos_l_body_y">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_body_z" parameterTypeRef="tos_l_body_z">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_fit_valid" parameterTypeRef="tos_l_fit_valid">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_fresh" parameterTypeRef="tos_l_fresh">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_l_known" parameterTypeRef="tos_l_known">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_lb_x" parameterTypeRef="tos_lb_x">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_lb_y" parameterTypeRef="tos_lb_y">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_lb_z" parameterTypeRef="tos_lb_z">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_locked" parameterTypeRef="tos_locked">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_mode" parameterTypeRef="tos_mode">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_n" parameterTypeRef="tos_n">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_n_samples" parameterTypeRef="tos_n_samples">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_omega1_radps" parameterTypeRef="tos_omega1_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_phase_sigma_deg" parameterTypeRef="tos_phase_sigma_deg">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_armed" parameterTypeRef="tos_pulse_armed">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_count" parameterTypeRef="tos_pulse_count">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_extrap" parameterTypeRef="tos_pulse_extrap">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_locked" parameterTypeRef="tos_pulse_locked">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_t_us" parameterTypeRef="tos_pulse_t_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_time_coarse" parameterTypeRef="tos_pulse_time_coarse" shortDescription="TAI s since 1958">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulse_time_fine" parameterTypeRef="tos_pulse_time_fine" shortDescription="2^-24 s">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_pulses" parameterTypeRef="tos_pulses">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_reacq" parameterTypeRef="tos_reacq">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_resid_f32" parameterTypeRef="tos_resid_f32">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_resid_rad" parameterTypeRef="tos_resid_rad">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_status" parameterTypeRef="tos_status">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_t_ref_us" parameterTypeRef="tos_t_ref_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_ts0_us" parameterTypeRef="tos_ts0_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_ts1_us" parameterTypeRef="tos_ts1_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_ts2_us" parameterTypeRef="tos_ts2_us">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_w1_radps" parameterTypeRef="tos_w1_radps">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_window_done" parameterTypeRef="tos_window_done">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_windows_ok" parameterTypeRef="tos_windows_ok">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_windows_refused" parameterTypeRef="tos_windows_refused">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_windows_short" parameterTypeRef="tos_windows_short">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_x0" parameterTypeRef="tos_x0">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="tos_x1" parameterTypeRef="tos_x1">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ttq_count" parameterTypeRef="ttq_count">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ttq_executed" parameterTypeRef="ttq_executed">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
      <Parameter name="ttq_refused" parameterTypeRef="ttq_refused">
        <ParameterProperties dataSource="telemetered" persistence="true"/>
      </Parameter>
    </ParameterSet>
    <ContainerSet>
      <SequenceContainer name="acc_fail" abstract="false" shortDescription="TC acceptance failure (nothing applied)">
        <EntryList>
          <ParameterRefEntry parameterRef="req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="failure_code">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>21</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="acc_ok" abstract="false" shortDescription="TC acceptance success">
        <EntryList>
          <ParameterRefEntry parameterRef="req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>19</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="alive" abstract="false" shortDescription="are-you-alive connection test report">
        <EntryList/>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>17</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>15</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="busloop_fields" abstract="false" shortDescription="busloop application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="exec_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_bdot_x_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_bdot_y_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_bdot_z_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_m_x_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_m_y_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_m_z_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_steps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_mag_invalid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>150</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>89</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="busloop_report" abstract="false" shortDescription="bus-loop B-dot report">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="bdot_x_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="bdot_y_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="bdot_z_nTps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="m_x_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="m_y_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="m_z_Am2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="bl_steps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="bl_mag_invalid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="busloop_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>129</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>74</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="ccsds_space_packet" abstract="true" shortDescription="CCSDS 133.0-B-1 Space Packet">
        <LongDescription>
Represents a Space Packet as defined in CCSDS 133.0-B-1

The first 6 bytes of a Space Packet are known as the
&quot;Primary Header&quot;.
</LongDescription>
        <BinaryEncoding>
          <SizeInBits>
            <FixedValue>48</FixedValue>
          </SizeInBits>
        </BinaryEncoding>
        <EntryList>
          <ParameterRefEntry parameterRef="ccsds_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ccsds_packet_sequence">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ccsds_packet_length">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
      </SequenceContainer>
      <SequenceContainer name="demo_fields" abstract="false" shortDescription="demo application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="exec_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_q0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_q1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_q2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_q3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_phase_rad">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_tm_packets">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>149</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>73</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="demo_summary" abstract="false" shortDescription="demo application summary">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ds_q0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ds_q1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ds_q2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ds_q3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_phase_rad">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_spin_steps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_slow_steps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="demo_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>129</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>66</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="done_fail" abstract="false" shortDescription="TC execution failed (the handler refused it; nothing applied)">
        <EntryList>
          <ParameterRefEntry parameterRef="req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="failure_code">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="fail_opcode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>8</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>23</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="done_ok" abstract="false" shortDescription="TC execution completed">
        <EntryList>
          <ParameterRefEntry parameterRef="req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>7</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>19</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="exec_hk" abstract="false" shortDescription="executive housekeeping (every hk interval">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="frame">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ttq_count">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="mode_transitions">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tc_accepted">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tc_rejected">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ttq_executed">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ttq_refused">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="task_errors">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tm_dropped">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="time_errors">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>17</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>55</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="ggacs_phase_event" abstract="false" shortDescription="USSP phase transition (event)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="phase_from">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="phase_to">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="phase_reason">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="phase_retries">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>98</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>22</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="ggacs_status" abstract="false" shortDescription="USSP sequencer status">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_phase">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_lib_window_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_lib_bound_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_pole_angle_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_mag_rate_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_mag_angle_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_earth_pointing">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="gg_devices">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>97</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>40</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="interball_fields" abstract="false" shortDescription="interball application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="exec_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_gamma_rad">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_omega1_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_phase_sigma_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_flags">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_locked">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_extrapolating">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_alg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_alg2_solution">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_armed">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_t_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_window_done">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_fit_valid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_fresh">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_body_x">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_body_y">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_body_z">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l_known">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0_x">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0_y">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0_z">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_resid_rad">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_n_samples">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_windows_ok">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_windows_refused">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_windows_short">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_hist_rejects">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_reacq">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulses">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_status">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_valid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_r_x_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_r_y_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_r_z_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_steps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>145</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>297</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="mode_event" abstract="false" shortDescription="mode transition (informative event)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="mode_from">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="mode_to">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="mode_reason">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>18</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>21</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="orbit_state" abstract="false" shortDescription="onboard orbit state">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_status">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_flags">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_r_x_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_r_y_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_r_z_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_v_x_kmps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_v_y_kmps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orb_v_z_kmps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_steps_hk">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_monitor_trips">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="orbit_err_est_km">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>33</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>79</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="param_report" abstract="false" shortDescription="ST[20] parameter value report, one per requested parameter (N = 1; value in the parameter's unit)">
        <EntryList>
          <ParameterRefEntry parameterRef="param_n">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="param_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="param_value">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>20</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>26</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="param_report_u8" abstract="false" shortDescription="ST[20] parameter value report of a u8 / bool / enum parameter (N = 1)">
        <EntryList>
          <ParameterRefEntry parameterRef="param_n">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="param_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="param_value_u8">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>20</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>19</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="pus_tm" abstract="true">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_version">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_time_ref_status">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_service">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_subtype">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_msg_counter">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_destination_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_cuc_coarse">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="pus_cuc_fine">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="ccsds_space_packet">
          <RestrictionCriteria>
            <BooleanExpression>
              <Condition>
                <ParameterInstanceRef parameterRef="ccsds_packet_id/type" useCalibratedValue="true"/>
                <ComparisonOperator>==</ComparisonOperator>
                <Value>TM</Value>
              </Condition>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="rosat_fdir_event" abstract="false" shortDescription="ROSAT sensor FDIR flag raised (rosat_fdir.h bit: 1 mag dead, 2 mag stuck, 4 mag clamped, 8 mag off-model, 16 sun dead, 32 gyro excluded, 64 gyro invalid)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="fdir_flag">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="fdir_flags">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="fdir_gyro_failed">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="fdir_t_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>82</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>28</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="rosat_fields" abstract="false" shortDescription="rosat application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="exec_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_q0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_q1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_q2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_q3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_x_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_y_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_z_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_rate_src">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_rate_switches">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_magrate_new">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_magrate_t_s">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_perp_x_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_perp_y_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_w_perp_z_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_unobservable">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_obs_metric">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_in_shadow">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_unloading">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_coils_on">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_att_residual_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_att_updates">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_drift0_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_drift1_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_ctrl_err_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_star_gate_ok">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_status_errors">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_flags">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_gyro_failed">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_events">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_mag_refused">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_resid0_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rosat_fdir_resid1_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>147</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>281</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="rosat_hk" abstract="false" shortDescription="ROSAT attitude housekeeping">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_q0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_q1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_q2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_q3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_w_x">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_w_y">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_w_z">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_drift0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_drift1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_switches">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_src">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_flags">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ros_errors">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>81</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>89</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="rosat_rate_switch" abstract="false" shortDescription="ROSAT rate source switch (event)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rate_from">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rate_to">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rate_reason">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="rate_t_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>82</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>28</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="scd_fields" abstract="false" shortDescription="scd application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_dss_rpm">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_dss_valid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_toggle_rpm">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_toggle_valid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_mag_rpm">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_mag_valid">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_mag_reason">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_aliasing">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_sun_aspect_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_auto_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_coil_enabled">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_coil_inhibited">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_coil_select">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_plane_polarity">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_b_ctrl_mG">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_bias_x_mG">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_bias_y_mG">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_axial_polarity">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_active">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_pending">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>146</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>185</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="scd_hk" abstract="false" shortDescription="SCD spin-rate and coil housekeeping">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_dss_rpm_f">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_toggle_rpm_f">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_rate_gyro_rpm_f">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_b_ctrl_mG_f">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_sun_aspect_deg_f">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_valid_bits">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_auto_mode_hk">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_coil">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_sw_polarity">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_polarity">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_id_hk">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_left">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_segments_done">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_activations">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>65</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>53</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="scd_mnv_event" abstract="false" shortDescription="SCD closed-loop precession stopped or refused (reason 2 reached / 3 sun-aspect guard / 5 refused; app_scd.h)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_reason">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_saa_est_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="scd_mnv_err_est_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>65</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>26</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="sched_detail" abstract="false" shortDescription="ST[11] time-based schedule detail report, one per queued activity in release order (N = 1): release time (onboard TT us), request ID, the activity's service/subtype and application data length">
        <EntryList>
          <ParameterRefEntry parameterRef="sched_n">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_release_t_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_service">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_subtype">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_data_len">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>11</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>10</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>31</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="sched_summary" abstract="false" shortDescription="ST[11] time-based schedule summary report, one per queued activity in release order (N = 1): release time (CUC 4+3) and request ID">
        <EntryList>
          <ParameterRefEntry parameterRef="sched_sum_n">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_sum_release_coarse">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_sum_release_fine">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_sum_req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="sched_sum_req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>11</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>13</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>27</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="start_ok" abstract="false" shortDescription="TC execution started">
        <EntryList>
          <ParameterRefEntry parameterRef="req_packet_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="req_seq_ctrl">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>16</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>19</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="tc_refused_event" abstract="false" shortDescription="a telecommand refused (low-severity anomaly event)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="refused_opcode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="refused_status">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>18</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>2</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>20</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="tos_pulse" abstract="false" shortDescription="TS (top-of-spin) pulse: the instant the platform timer fired (CUC 4+3), the pulse count, whether the estimator was locked when it armed the pulse and whether it was extrapolating (informative event, one per pulse)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_time_coarse">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_time_fine">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_count">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_locked">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_pulse_extrap">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>49</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>5</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>1</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>30</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="tos_window" abstract="false" shortDescription="TOS window report (fit">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_t_ref_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_a0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_a1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_a2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_a3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_a4">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_b0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_b1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_b2">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_b3">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_b4">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_w1_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_cw1_radps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_lb_x">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_lb_y">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_lb_z">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0r_x">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0r_y">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_l0r_z">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_ts0_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_ts1_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_ts2_us">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_x0">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_x1">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_resid_f32">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_cond">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_n">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_flags_w">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_active_alg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="tos_mode">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>49</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>225</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
      <SequenceContainer name="ussp_fields" abstract="false" shortDescription="ussp application telemetry fields (fsw.csv columns)">
        <EntryList>
          <ParameterRefEntry parameterRef="pus_id">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_phase">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_lib_window_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_lib_bound_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_pole_angle_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_mag_rate_dps">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_mag_angle_deg">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_earth_pointing">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_float_caged">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_spring_on">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_boom_deploy">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_retries">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
          <ParameterRefEntry parameterRef="ggacs_transitions">
            <LocationInContainerInBits referenceLocation="previousEntry">
              <FixedValue>0</FixedValue>
            </LocationInContainerInBits>
          </ParameterRefEntry>
        </EntryList>
        <BaseContainer containerRef="pus_tm">
          <RestrictionCriteria>
            <BooleanExpression>
              <ANDedConditions>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_id/apid" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>148</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_service" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>3</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="pus_subtype" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>25</Value>
                </Condition>
                <Condition>
                  <ParameterInstanceRef parameterRef="ccsds_packet_length" useCalibratedValue="true"/>
                  <ComparisonOperator>==</ComparisonOperator>
                  <Value>113</Value>
                </Condition>
              </ANDedConditions>
            </BooleanExpression>
          </RestrictionCriteria>
        </BaseContainer>
      </SequenceContainer>
    </ContainerSet>
  </TelemetryMetaData>
  <CommandMetaData>
    <ArgumentTypeSet>
      <BooleanArgumentType name="ccsds_space_packet__ccsds_secondary_header" zeroStringValue="Not Present" oneStringValue="Present">
        <IntegerDataEncoding sizeInBits="1" encoding="unsigned"/>
      </BooleanArgumentType>
      <IntegerArgumentType name="ccsds_space_packet__ccsds_apid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="11" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="exec_set_mode__mode" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="hk_disable__hk_sid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="hk_enable__hk_sid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="hk_interval__hk_sid" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="hk_interval__hk_frames" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="orbit_uplink__epoch_us" signed="true" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <FloatArgumentType name="orbit_uplink__r_x_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="orbit_uplink__r_y_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="orbit_uplink__r_z_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="orbit_uplink__v_x_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="orbit_uplink__v_y_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="orbit_uplink__v_z_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="param_report_req__n" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="param_report_req__param_id" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="param_report_req__more_ids">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=0</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=64</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <DynamicValue>
              <ParameterInstanceRef parameterRef="_yamcs_ignore"/>
            </DynamicValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="param_set__n" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="param_set__param_id" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <FloatArgumentType name="param_set__param_value" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <BinaryArgumentType name="param_set__more_values">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=0</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=64</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <DynamicValue>
              <ParameterInstanceRef parameterRef="_yamcs_ignore"/>
            </DynamicValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="param_set_refs_field_degree__value" signed="false" sizeInBits="8">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0" maxInclusive="13"/>
        </ValidRangeSet>
      </IntegerArgumentType>
      <BooleanArgumentType name="param_set_rosat_euler_coil_torque__value" zeroStringValue="False" oneStringValue="True">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </BooleanArgumentType>
      <FloatArgumentType name="param_set_rosat_kd__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">N m s/rad</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="10000.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_rosat_kp__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">N m/rad</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="100.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_rosat_unload_gain__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">1/s</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="1.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <BooleanArgumentType name="param_set_rosat_unload_inhibit_shadow__value" zeroStringValue="False" oneStringValue="True">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </BooleanArgumentType>
      <FloatArgumentType name="param_set_rosat_update_limit_deg__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">deg</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="11.45"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <BooleanArgumentType name="param_set_spincoil_lead__value" zeroStringValue="False" oneStringValue="True">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </BooleanArgumentType>
      <FloatArgumentType name="param_set_spincoil_m_c_Am2__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">A m^2</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.1" maxInclusive="100.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_spincoil_m_s_Am2__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">A m^2</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.1" maxInclusive="100.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_spincoil_mag_min_perp_ratio__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">1</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="0.99"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_c_ratio__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">1</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="1e-06" maxInclusive="2.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_extrap_s__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">s</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="7200.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <EnumeratedArgumentType name="param_set_tos_harmonics__value">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
        <EnumerationList>
          <Enumeration value="0" label="none"/>
          <Enumeration value="1" label="spin"/>
          <Enumeration value="2" label="nutation"/>
          <Enumeration value="3" label="spin_nutation"/>
        </EnumerationList>
      </EnumeratedArgumentType>
      <FloatArgumentType name="param_set_tos_max_phase_unc_deg__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">deg</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.001" maxInclusive="180.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_max_resid_deg__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">deg</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="57.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_outlier_deg__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">deg</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.01" maxInclusive="180.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_reject_sigma__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">1</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="1.0" maxInclusive="100.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <FloatArgumentType name="param_set_tos_shadow_extrap_s__value" sizeInBits="64">
        <UnitSet>
          <Unit form="calibrated">s</Unit>
        </UnitSet>
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
        <ValidRangeSet validRangeAppliesToCalibrated="true">
          <ValidRange minInclusive="0.0" maxInclusive="7200.0"/>
        </ValidRangeSet>
      </FloatArgumentType>
      <BooleanArgumentType name="param_set_tos_use_codes__value" zeroStringValue="False" oneStringValue="True">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </BooleanArgumentType>
      <IntegerArgumentType name="pus_tc__pus_service" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="pus_tc__pus_subtype" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="rosat_gyro_mask__gyro_mask" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <FloatArgumentType name="rosat_set_att__q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_att__q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_att__q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_att__q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_target__q0" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_target__q1" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_target__q2" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="rosat_set_target__q3" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="rosat_unload_shadow__inhibit" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <FloatArgumentType name="rosat_update_limit__limit_rad" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="scd_mnv_block__mnv_id" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="scd_mnv_block__n" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="scd_mnv_block__segments">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=0</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=64</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <DynamicValue>
              <ParameterInstanceRef parameterRef="_yamcs_ignore"/>
            </DynamicValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <IntegerArgumentType name="scd_mnv_segment__mnv_id" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="scd_mnv_segment__polarity" signed="true" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="twosComplement"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="scd_mnv_segment__duration_s" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="32" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="scd_select_coil__coil" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <FloatArgumentType name="scd_set_gate__b_on_mG" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="scd_set_gate__b_off_mG" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="scd_set_mode__auto_mode" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <FloatArgumentType name="scd_set_rate_limits__on_below_rpm" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="scd_set_rate_limits__off_above_rpm" sizeInBits="32">
        <FloatDataEncoding sizeInBits="32" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="sched_delete__n" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="sched_delete__req_packet_id" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="sched_delete__req_seq_ctrl" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="16" encoding="unsigned" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <BinaryArgumentType name="sched_delete__more_ids">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=0</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=64</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <DynamicValue>
              <ParameterInstanceRef parameterRef="_yamcs_ignore"/>
            </DynamicValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <BinaryArgumentType name="sched_insert__release_time">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=7</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=7</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <FixedValue>56</FixedValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <BinaryArgumentType name="sched_insert__tc_packet">
        <AncillaryDataSet>
          <AncillaryData name="Yamcs">minLength=0</AncillaryData>
          <AncillaryData name="Yamcs">maxLength=64</AncillaryData>
        </AncillaryDataSet>
        <BinaryDataEncoding>
          <SizeInBits>
            <DynamicValue>
              <ParameterInstanceRef parameterRef="_yamcs_ignore"/>
            </DynamicValue>
          </SizeInBits>
        </BinaryDataEncoding>
      </BinaryArgumentType>
      <FloatArgumentType name="tos_set_c__c" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_l0__l0_x" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_l0__l0_y" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_l0__l0_z" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="tos_set_mode__tos_mode" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="tos_set_orbit__epoch_us" signed="true" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <FloatArgumentType name="tos_set_orbit__r_x_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_orbit__r_y_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_orbit__r_z_km" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_orbit__v_x_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_orbit__v_y_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_orbit__v_z_kmps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="tos_set_phase_rate__t_us" signed="true" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <FloatArgumentType name="tos_set_phase_rate__gamma_rad" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_phase_rate__omega1_radps" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <FloatArgumentType name="tos_set_step__step_s" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="tos_set_ts__t_ts_us" signed="true" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="64" encoding="twosComplement" byteOrder="mostSignificantByteFirst"/>
      </IntegerArgumentType>
      <FloatArgumentType name="tos_set_ts__period_s" sizeInBits="64">
        <FloatDataEncoding sizeInBits="64" encoding="IEEE754_1985" byteOrder="mostSignificantByteFirst"/>
      </FloatArgumentType>
      <IntegerArgumentType name="ussp_autonomy__resume" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="ussp_cage__caged" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="ussp_set_phase__phase" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
      <IntegerArgumentType name="ussp_spring__spring_on" signed="false" sizeInBits="32">
        <IntegerDataEncoding sizeInBits="8" encoding="unsigned"/>
      </IntegerArgumentType>
    </ArgumentTypeSet>
    <MetaCommandSet>
      <MetaCommand name="are_you_alive" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="17"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="are_you_alive">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ccsds_space_packet" abstract="true" shortDescription="CCSDS 133.0-B-1 Space Packet">
        <LongDescription>
Represents a Space Packet as defined in CCSDS 133.0-B-1

The first 6 bytes of a Space Packet are known as the
&quot;Primary Header&quot;.
</LongDescription>
        <ArgumentList>
          <Argument name="ccsds_secondary_header" argumentTypeRef="ccsds_space_packet__ccsds_secondary_header"/>
          <Argument name="ccsds_apid" argumentTypeRef="ccsds_space_packet__ccsds_apid"/>
        </ArgumentList>
        <CommandContainer name="ccsds_space_packet">
          <EntryList>
            <FixedValueEntry binaryValue="00" sizeInBits="3" name="ccsds_version">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="01" sizeInBits="1" name="ccsds_type">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="ccsds_secondary_header">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="ccsds_apid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <FixedValueEntry binaryValue="03" sizeInBits="2" name="ccsds_group_flags">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0000" sizeInBits="14" name="ccsds_source_sequence_count" shortDescription="Value set by Yamcs during link post-processing">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0000" sizeInBits="16" name="ccsds_packet_length" shortDescription="Value set by Yamcs during link post-processing">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
          </EntryList>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="exec_noop" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="exec_noop">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="exec_set_mode" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="mode" argumentTypeRef="exec_set_mode__mode"/>
        </ArgumentList>
        <CommandContainer name="exec_set_mode">
          <EntryList>
            <ArgumentRefEntry argumentRef="mode">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="exec_ttq_clear" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="exec_ttq_clear">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="hk_disable" abstract="false" shortDescription="disable the periodic generation of report SID">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="3"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="6"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="hk_sid" argumentTypeRef="hk_disable__hk_sid"/>
        </ArgumentList>
        <CommandContainer name="hk_disable">
          <EntryList>
            <ArgumentRefEntry argumentRef="hk_sid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="hk_enable" abstract="false" shortDescription="enable the periodic generation of report SID">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="3"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="hk_sid" argumentTypeRef="hk_enable__hk_sid"/>
        </ArgumentList>
        <CommandContainer name="hk_enable">
          <EntryList>
            <ArgumentRefEntry argumentRef="hk_sid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="hk_interval" abstract="false" shortDescription="collection interval of an executive-generated report (SID 1 or the application's), frames 1..600">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="3"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="31"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="hk_sid" argumentTypeRef="hk_interval__hk_sid"/>
          <Argument name="hk_frames" argumentTypeRef="hk_interval__hk_frames"/>
        </ArgumentList>
        <CommandContainer name="hk_interval">
          <EntryList>
            <ArgumentRefEntry argumentRef="hk_sid">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="hk_frames">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="orbit_uplink" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="32"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="epoch_us" argumentTypeRef="orbit_uplink__epoch_us"/>
          <Argument name="r_x_km" argumentTypeRef="orbit_uplink__r_x_km"/>
          <Argument name="r_y_km" argumentTypeRef="orbit_uplink__r_y_km"/>
          <Argument name="r_z_km" argumentTypeRef="orbit_uplink__r_z_km"/>
          <Argument name="v_x_kmps" argumentTypeRef="orbit_uplink__v_x_kmps"/>
          <Argument name="v_y_kmps" argumentTypeRef="orbit_uplink__v_y_kmps"/>
          <Argument name="v_z_kmps" argumentTypeRef="orbit_uplink__v_z_kmps"/>
        </ArgumentList>
        <CommandContainer name="orbit_uplink">
          <EntryList>
            <ArgumentRefEntry argumentRef="epoch_us">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_x_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_y_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_z_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_x_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_y_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_z_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_report_req" abstract="false" shortDescription="report N parameters (one ST[20,2] each); all IDs known or nothing reported">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="n" argumentTypeRef="param_report_req__n"/>
          <Argument name="param_id" argumentTypeRef="param_report_req__param_id"/>
          <Argument name="more_ids" argumentTypeRef="param_report_req__more_ids"/>
        </ArgumentList>
        <CommandContainer name="param_report_req">
          <EntryList>
            <ArgumentRefEntry argumentRef="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="more_ids">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set" abstract="false" shortDescription="set N parameters (ID u16, then the value in the parameter's type: f64, or u8 for u8/bool/enum; here the first as f64, param_set_NAME for each parameter's own type); all in range or nothing set">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="n" argumentTypeRef="param_set__n"/>
          <Argument name="param_id" argumentTypeRef="param_set__param_id"/>
          <Argument name="param_value" argumentTypeRef="param_set__param_value"/>
          <Argument name="more_values" argumentTypeRef="param_set__more_values"/>
        </ArgumentList>
        <CommandContainer name="param_set">
          <EntryList>
            <ArgumentRefEntry argumentRef="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="param_value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="more_values">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_refs_field_degree" abstract="false" shortDescription="ST[20,3] set refs.field_degree (rosat, ID 46): onboard IGRF degree when the pool">
        <LongDescription>ST[20,3] set refs.field_degree (rosat, ID 46): onboard IGRF degree when the pool has no field (0: none; parameter check 0 .. 13)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_refs_field_degree__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_refs_field_degree">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="002e" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_euler_coil_torque" abstract="false" shortDescription="ST[20,3] set rosat.euler_coil_torque (rosat, ID 45): the coil torque in the Eule">
        <LongDescription>ST[20,3] set rosat.euler_coil_torque (rosat, ID 45): the coil torque in the Euler prior of the attitude estimator (not as flown)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_euler_coil_torque__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_euler_coil_torque">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="002d" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_kd" abstract="false" shortDescription="ST[20,3] set rosat.kd (rosat, ID 42): attitude controller derivative gain">
        <LongDescription>ST[20,3] set rosat.kd (rosat, ID 42): attitude controller derivative gain</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_kd__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_kd">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="002a" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_kp" abstract="false" shortDescription="ST[20,3] set rosat.kp (rosat, ID 41): attitude controller proportional gain">
        <LongDescription>ST[20,3] set rosat.kp (rosat, ID 41): attitude controller proportional gain</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_kp__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_kp">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0029" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_unload_gain" abstract="false" shortDescription="ST[20,3] set rosat.unload_gain (rosat, ID 43): wheel momentum unloading gain">
        <LongDescription>ST[20,3] set rosat.unload_gain (rosat, ID 43): wheel momentum unloading gain</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_unload_gain__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_unload_gain">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="002b" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_unload_inhibit_shadow" abstract="false" shortDescription="ST[20,3] set rosat.unload_inhibit_shadow (rosat, ID 44): wheel unloading inhibit">
        <LongDescription>ST[20,3] set rosat.unload_inhibit_shadow (rosat, ID 44): wheel unloading inhibited in the Earth's shadow (TC rosat_unload_shadow)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_unload_inhibit_shadow__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_unload_inhibit_shadow">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="002c" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_rosat_update_limit_deg" abstract="false" shortDescription="ST[20,3] set rosat.update_limit_deg (rosat, ID 40): star update limit (TC rosat_">
        <LongDescription>ST[20,3] set rosat.update_limit_deg (rosat, ID 40): star update limit (TC rosat_update_limit: 0 .. 0.2 rad)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_rosat_update_limit_deg__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_rosat_update_limit_deg">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0028" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_spincoil_lead" abstract="false" shortDescription="ST[20,3] set spincoil.lead (scd, ID 23): half-sample lead compensation of the sp">
        <LongDescription>ST[20,3] set spincoil.lead (scd, ID 23): half-sample lead compensation of the spin-plane coil switching</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_spincoil_lead__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_spincoil_lead">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0017" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_spincoil_m_c_Am2" abstract="false" shortDescription="ST[20,3] set spincoil.m_c_Am2 (scd, ID 22): axial (precession) coil dipole">
        <LongDescription>ST[20,3] set spincoil.m_c_Am2 (scd, ID 22): axial (precession) coil dipole</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_spincoil_m_c_Am2__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_spincoil_m_c_Am2">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0016" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_spincoil_m_s_Am2" abstract="false" shortDescription="ST[20,3] set spincoil.m_s_Am2 (scd, ID 21): spin-plane coil dipole">
        <LongDescription>ST[20,3] set spincoil.m_s_Am2 (scd, ID 21): spin-plane coil dipole</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_spincoil_m_s_Am2__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_spincoil_m_s_Am2">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0015" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_spincoil_mag_min_perp_ratio" abstract="false" shortDescription="ST[20,3] set spincoil.mag_min_perp_ratio (scd, ID 20): magnetometer gyro: spin-p">
        <LongDescription>ST[20,3] set spincoil.mag_min_perp_ratio (scd, ID 20): magnetometer gyro: spin-plane field / |B| below which the window is cleared</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_spincoil_mag_min_perp_ratio__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_spincoil_mag_min_perp_ratio">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0014" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_c_ratio" abstract="false" shortDescription="ST[20,3] set tos.c_ratio (interball, ID 1): C = c_ratio * omega1 of the spin mod">
        <LongDescription>ST[20,3] set tos.c_ratio (interball, ID 1): C = c_ratio * omega1 of the spin model (ts_tos_config_check range)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_c_ratio__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_c_ratio">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0001" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_extrap_s" abstract="false" shortDescription="ST[20,3] set tos.extrap_s (interball, ID 2): pulses extrapolated at most this lo">
        <LongDescription>ST[20,3] set tos.extrap_s (interball, ID 2): pulses extrapolated at most this long after the last good window</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_extrap_s__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_extrap_s">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0002" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_harmonics" abstract="false" shortDescription="ST[20,3] set tos.harmonics (interball, ID 8): harmonic terms of the window fit (">
        <LongDescription>ST[20,3] set tos.harmonics (interball, ID 8): harmonic terms of the window fit (TS_TOS_HARM_* bits; config check: 0 .. 3)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_harmonics__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_harmonics">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0008" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_max_phase_unc_deg" abstract="false" shortDescription="ST[20,3] set tos.max_phase_unc_deg (interball, ID 7): phase uncertainty above wh">
        <LongDescription>ST[20,3] set tos.max_phase_unc_deg (interball, ID 7): phase uncertainty above which no pulse is armed</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_max_phase_unc_deg__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_max_phase_unc_deg">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0007" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_max_resid_deg" abstract="false" shortDescription="ST[20,3] set tos.max_resid_deg (interball, ID 4): window fit residual limit (con">
        <LongDescription>ST[20,3] set tos.max_resid_deg (interball, ID 4): window fit residual limit (config check: 0 .. 1 rad)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_max_resid_deg__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_max_resid_deg">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0004" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_outlier_deg" abstract="false" shortDescription="ST[20,3] set tos.outlier_deg (interball, ID 5): sample outlier threshold (config">
        <LongDescription>ST[20,3] set tos.outlier_deg (interball, ID 5): sample outlier threshold (config check: 1e-4 rad .. pi)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_outlier_deg__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_outlier_deg">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0005" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_reject_sigma" abstract="false" shortDescription="ST[20,3] set tos.reject_sigma (interball, ID 6): history rejection threshold in ">
        <LongDescription>ST[20,3] set tos.reject_sigma (interball, ID 6): history rejection threshold in sigma</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_reject_sigma__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_reject_sigma">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0006" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_shadow_extrap_s" abstract="false" shortDescription="ST[20,3] set tos.shadow_extrap_s (interball, ID 3): extrapolation limit in the E">
        <LongDescription>ST[20,3] set tos.shadow_extrap_s (interball, ID 3): extrapolation limit in the Earth's shadow</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_shadow_extrap_s__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_shadow_extrap_s">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0003" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="param_set_tos_use_codes" abstract="false" shortDescription="ST[20,3] set tos.use_codes (interball, ID 9): decode the sun sensor's K1/K2 code">
        <LongDescription>ST[20,3] set tos.use_codes (interball, ID 9): decode the sun sensor's K1/K2 codes onboard (0: take the pool's unit vector)</LongDescription>
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="20"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="value" argumentTypeRef="param_set_tos_use_codes__value"/>
        </ArgumentList>
        <CommandContainer name="param_set_tos_use_codes">
          <EntryList>
            <FixedValueEntry binaryValue="01" sizeInBits="8" name="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <FixedValueEntry binaryValue="0009" sizeInBits="16" name="param_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="value">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="pus_tc" abstract="true">
        <BaseMetaCommand metaCommandRef="ccsds_space_packet">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_secondary_header" argumentValue="Present"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="pus_service" argumentTypeRef="pus_tc__pus_service"/>
          <Argument name="pus_subtype" argumentTypeRef="pus_tc__pus_subtype"/>
        </ArgumentList>
        <CommandContainer name="pus_tc">
          <EntryList>
            <FixedValueEntry binaryValue="2f" sizeInBits="8" name="pus_version_ack">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
            <ArgumentRefEntry argumentRef="pus_service">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="pus_subtype">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <FixedValueEntry binaryValue="0000" sizeInBits="16" name="pus_source_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </FixedValueEntry>
          </EntryList>
          <BaseContainer containerRef="ccsds_space_packet"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="rosat_gyro_mask" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="80"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="gyro_mask" argumentTypeRef="rosat_gyro_mask__gyro_mask"/>
        </ArgumentList>
        <CommandContainer name="rosat_gyro_mask">
          <EntryList>
            <ArgumentRefEntry argumentRef="gyro_mask">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="rosat_set_att" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="80"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="q0" argumentTypeRef="rosat_set_att__q0"/>
          <Argument name="q1" argumentTypeRef="rosat_set_att__q1"/>
          <Argument name="q2" argumentTypeRef="rosat_set_att__q2"/>
          <Argument name="q3" argumentTypeRef="rosat_set_att__q3"/>
        </ArgumentList>
        <CommandContainer name="rosat_set_att">
          <EntryList>
            <ArgumentRefEntry argumentRef="q0">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q1">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q2">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q3">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="rosat_set_target" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="80"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="q0" argumentTypeRef="rosat_set_target__q0"/>
          <Argument name="q1" argumentTypeRef="rosat_set_target__q1"/>
          <Argument name="q2" argumentTypeRef="rosat_set_target__q2"/>
          <Argument name="q3" argumentTypeRef="rosat_set_target__q3"/>
        </ArgumentList>
        <CommandContainer name="rosat_set_target">
          <EntryList>
            <ArgumentRefEntry argumentRef="q0">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q1">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q2">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="q3">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="rosat_unload_shadow" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="80"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="4"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="inhibit" argumentTypeRef="rosat_unload_shadow__inhibit"/>
        </ArgumentList>
        <CommandContainer name="rosat_unload_shadow">
          <EntryList>
            <ArgumentRefEntry argumentRef="inhibit">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="rosat_update_limit" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="80"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="limit_rad" argumentTypeRef="rosat_update_limit__limit_rad"/>
        </ArgumentList>
        <CommandContainer name="rosat_update_limit">
          <EntryList>
            <ArgumentRefEntry argumentRef="limit_rad">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_mnv_abort" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="17"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="scd_mnv_abort">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_mnv_block" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="18"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="mnv_id" argumentTypeRef="scd_mnv_block__mnv_id"/>
          <Argument name="n" argumentTypeRef="scd_mnv_block__n"/>
          <Argument name="segments" argumentTypeRef="scd_mnv_block__segments"/>
        </ArgumentList>
        <CommandContainer name="scd_mnv_block">
          <EntryList>
            <ArgumentRefEntry argumentRef="mnv_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="segments">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_mnv_segment" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="16"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="mnv_id" argumentTypeRef="scd_mnv_segment__mnv_id"/>
          <Argument name="polarity" argumentTypeRef="scd_mnv_segment__polarity"/>
          <Argument name="duration_s" argumentTypeRef="scd_mnv_segment__duration_s"/>
        </ArgumentList>
        <CommandContainer name="scd_mnv_segment">
          <EntryList>
            <ArgumentRefEntry argumentRef="mnv_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="polarity">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="duration_s">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_select_coil" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="coil" argumentTypeRef="scd_select_coil__coil"/>
        </ArgumentList>
        <CommandContainer name="scd_select_coil">
          <EntryList>
            <ArgumentRefEntry argumentRef="coil">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_set_gate" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="4"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="b_on_mG" argumentTypeRef="scd_set_gate__b_on_mG"/>
          <Argument name="b_off_mG" argumentTypeRef="scd_set_gate__b_off_mG"/>
        </ArgumentList>
        <CommandContainer name="scd_set_gate">
          <EntryList>
            <ArgumentRefEntry argumentRef="b_on_mG">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="b_off_mG">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_set_mode" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="auto_mode" argumentTypeRef="scd_set_mode__auto_mode"/>
        </ArgumentList>
        <CommandContainer name="scd_set_mode">
          <EntryList>
            <ArgumentRefEntry argumentRef="auto_mode">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="scd_set_rate_limits" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="64"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="on_below_rpm" argumentTypeRef="scd_set_rate_limits__on_below_rpm"/>
          <Argument name="off_above_rpm" argumentTypeRef="scd_set_rate_limits__off_above_rpm"/>
        </ArgumentList>
        <CommandContainer name="scd_set_rate_limits">
          <EntryList>
            <ArgumentRefEntry argumentRef="on_below_rpm">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="off_above_rpm">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_delete" abstract="false" shortDescription="delete N queued activities by request ID (packet ID, sequence control); all found or nothing deleted">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="n" argumentTypeRef="sched_delete__n"/>
          <Argument name="req_packet_id" argumentTypeRef="sched_delete__req_packet_id"/>
          <Argument name="req_seq_ctrl" argumentTypeRef="sched_delete__req_seq_ctrl"/>
          <Argument name="more_ids" argumentTypeRef="sched_delete__more_ids"/>
        </ArgumentList>
        <CommandContainer name="sched_delete">
          <EntryList>
            <ArgumentRefEntry argumentRef="n">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="req_packet_id">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="req_seq_ctrl">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="more_ids">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_disable" abstract="false" shortDescription="disable the release (queued TCs stay)">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="sched_disable">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_enable" abstract="false" shortDescription="enable the release of time-tagged TCs">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="sched_enable">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_insert" abstract="false" shortDescription="insert one activity: release time (CUC 4+3) and a complete mission TC packet">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="4"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="release_time" argumentTypeRef="sched_insert__release_time"/>
          <Argument name="tc_packet" argumentTypeRef="sched_insert__tc_packet"/>
        </ArgumentList>
        <CommandContainer name="sched_insert">
          <EntryList>
            <ArgumentRefEntry argumentRef="release_time">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="tc_packet">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_list" abstract="false" shortDescription="report every queued activity (one ST[11,10] each, in release order)">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="16"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="sched_list">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_reset" abstract="false" shortDescription="delete every queued TC">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="sched_reset">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="sched_summary_req" abstract="false" shortDescription="summary-report every queued activity (one ST[11,13] each, in release order)">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="16"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="11"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="17"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="sched_summary_req">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_c" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="c" argumentTypeRef="tos_set_c__c"/>
        </ArgumentList>
        <CommandContainer name="tos_set_c">
          <EntryList>
            <ArgumentRefEntry argumentRef="c">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_l0" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="l0_x" argumentTypeRef="tos_set_l0__l0_x"/>
          <Argument name="l0_y" argumentTypeRef="tos_set_l0__l0_y"/>
          <Argument name="l0_z" argumentTypeRef="tos_set_l0__l0_z"/>
        </ArgumentList>
        <CommandContainer name="tos_set_l0">
          <EntryList>
            <ArgumentRefEntry argumentRef="l0_x">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="l0_y">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="l0_z">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_mode" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="6"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="tos_mode" argumentTypeRef="tos_set_mode__tos_mode"/>
        </ArgumentList>
        <CommandContainer name="tos_set_mode">
          <EntryList>
            <ArgumentRefEntry argumentRef="tos_mode">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_orbit" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="epoch_us" argumentTypeRef="tos_set_orbit__epoch_us"/>
          <Argument name="r_x_km" argumentTypeRef="tos_set_orbit__r_x_km"/>
          <Argument name="r_y_km" argumentTypeRef="tos_set_orbit__r_y_km"/>
          <Argument name="r_z_km" argumentTypeRef="tos_set_orbit__r_z_km"/>
          <Argument name="v_x_kmps" argumentTypeRef="tos_set_orbit__v_x_kmps"/>
          <Argument name="v_y_kmps" argumentTypeRef="tos_set_orbit__v_y_kmps"/>
          <Argument name="v_z_kmps" argumentTypeRef="tos_set_orbit__v_z_kmps"/>
        </ArgumentList>
        <CommandContainer name="tos_set_orbit">
          <EntryList>
            <ArgumentRefEntry argumentRef="epoch_us">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_x_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_y_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="r_z_km">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_x_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_y_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="v_z_kmps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_phase_rate" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="4"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="t_us" argumentTypeRef="tos_set_phase_rate__t_us"/>
          <Argument name="gamma_rad" argumentTypeRef="tos_set_phase_rate__gamma_rad"/>
          <Argument name="omega1_radps" argumentTypeRef="tos_set_phase_rate__omega1_radps"/>
        </ArgumentList>
        <CommandContainer name="tos_set_phase_rate">
          <EntryList>
            <ArgumentRefEntry argumentRef="t_us">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="gamma_rad">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="omega1_radps">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_step" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="7"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="step_s" argumentTypeRef="tos_set_step__step_s"/>
        </ArgumentList>
        <CommandContainer name="tos_set_step">
          <EntryList>
            <ArgumentRefEntry argumentRef="step_s">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="tos_set_ts" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="48"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="t_ts_us" argumentTypeRef="tos_set_ts__t_ts_us"/>
          <Argument name="period_s" argumentTypeRef="tos_set_ts__period_s"/>
        </ArgumentList>
        <CommandContainer name="tos_set_ts">
          <EntryList>
            <ArgumentRefEntry argumentRef="t_ts_us">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
            <ArgumentRefEntry argumentRef="period_s">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_autonomy" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="3"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="resume" argumentTypeRef="ussp_autonomy__resume"/>
        </ArgumentList>
        <CommandContainer name="ussp_autonomy">
          <EntryList>
            <ArgumentRefEntry argumentRef="resume">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_cage" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="6"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="caged" argumentTypeRef="ussp_cage__caged"/>
        </ArgumentList>
        <CommandContainer name="ussp_cage">
          <EntryList>
            <ArgumentRefEntry argumentRef="caged">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_deploy" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="5"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="ussp_deploy">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_next" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="1"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="ussp_next">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_release" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="7"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <CommandContainer name="ussp_release">
          <EntryList/>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_set_phase" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="2"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="phase" argumentTypeRef="ussp_set_phase__phase"/>
        </ArgumentList>
        <CommandContainer name="ussp_set_phase">
          <EntryList>
            <ArgumentRefEntry argumentRef="phase">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
      <MetaCommand name="ussp_spring" abstract="false">
        <BaseMetaCommand metaCommandRef="pus_tc">
          <ArgumentAssignmentList>
            <ArgumentAssignment argumentName="ccsds_apid" argumentValue="96"/>
            <ArgumentAssignment argumentName="pus_service" argumentValue="128"/>
            <ArgumentAssignment argumentName="pus_subtype" argumentValue="4"/>
          </ArgumentAssignmentList>
        </BaseMetaCommand>
        <ArgumentList>
          <Argument name="spring_on" argumentTypeRef="ussp_spring__spring_on"/>
        </ArgumentList>
        <CommandContainer name="ussp_spring">
          <EntryList>
            <ArgumentRefEntry argumentRef="spring_on">
              <LocationInContainerInBits referenceLocation="previousEntry">
                <FixedValue>0</FixedValue>
              </LocationInContainerInBits>
            </ArgumentRefEntry>
          </EntryList>
          <BaseContainer containerRef="pus_tc"/>
        </CommandContainer>
        <DefaultSignificance consequenceLevel="normal"/>
        <VerifierSet/>
      </MetaCommand>
    </MetaCommandSet>
  </CommandMetaData>
</SpaceSystem>
