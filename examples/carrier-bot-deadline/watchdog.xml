<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>
<nta>
	<declaration>// A platform watchdog: 13 time units after start-up it may expire, and at
// 13 it must. When it expires is the environment's choice; a constraint
// (constraints.mtl) makes the expiry a violation.
bool Expired = false;</declaration>
	<template>
		<name x="5" y="5">Watchdog</name>
		<declaration>clock w;</declaration>
		<location id="wd0" x="0" y="0">
			<name x="-30" y="-34">running</name>
			<label kind="invariant" x="-30" y="17">w &lt;= 13</label>
		</location>
		<location id="wd1" x="220" y="0">
			<name x="190" y="-34">expired</name>
		</location>
		<init ref="wd0"/>
		<transition id="wd_expire" controllable="false">
			<source ref="wd0"/>
			<target ref="wd1"/>
			<label kind="guard" x="40" y="-20">w &gt;= 13</label>
			<label kind="assignment" x="40" y="4">Expired = true</label>
			<label kind="comments" x="40" y="24">expire</label>
		</transition>
	</template>
	<system>system Watchdog;</system>
</nta>
