<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>
<nta>
	<declaration>// The robot arm of the carrier bot (seed, Figure 2). The arm starts
// uncalibrated; calibrating it is the controller's decision (s_calibrate)
// and takes between 8 and 9 time units (a slow arm), the environment decides when it
// ends (e_calibrate). This arm is slower than the one of ../carrier-bot/arm.xml.
bool Calibrating = false;
bool Calibrated = false;</declaration>
	<template>
		<name x="5" y="5">Arm</name>
		<declaration>clock c;</declaration>
		<location id="arm0" x="-200" y="0">
			<name x="-240" y="-34">uncalibrated</name>
		</location>
		<location id="arm1" x="0" y="0">
			<name x="-30" y="-34">calibrating</name>
			<label kind="invariant" x="-20" y="17">c &lt;= 9</label>
		</location>
		<location id="arm2" x="200" y="0">
			<name x="170" y="-34">calibrated</name>
		</location>
		<init ref="arm0"/>
		<transition id="arm_s_calibrate">
			<source ref="arm0"/>
			<target ref="arm1"/>
			<label kind="assignment" x="-170" y="4">c = 0, Calibrating = true</label>
			<label kind="comments" x="-170" y="24">s_calibrate</label>
		</transition>
		<transition id="arm_e_calibrate" controllable="false">
			<source ref="arm1"/>
			<target ref="arm2"/>
			<label kind="guard" x="30" y="-20">c &gt;= 8</label>
			<label kind="assignment" x="30" y="4">Calibrating = false, Calibrated = true</label>
			<label kind="comments" x="30" y="24">e_calibrate</label>
		</transition>
	</template>
	<system>system Arm;</system>
	<queries>
		<query>
			<formula>E&lt;&gt; Arm.calibrated</formula>
			<comment>The arm can be calibrated.</comment>
		</query>
	</queries>
</nta>
