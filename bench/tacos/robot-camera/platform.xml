<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE nta PUBLIC '-//Uppaal Team//DTD Flat System 1.6//EN' 'http://www.it.uu.se/research/group/darts/uppaal/flat-1_6.dtd'>
<nta>
	<declaration>// TACoS's robot-with-camera benchmark (test/benchmark_robot.cpp, morxa/tacos
// 49761dc) as a platform network. TACoS's words are action words; every edge
// records its action in last_action so that constraints can name actions.
// Robot edges are the environment's (controllable="false"), camera edges the
// controller's, as in the benchmark.
const int A_NONE = 0;
const int A_MOVE = 1;
const int A_ARRIVE = 2;
const int A_PICK = 3;
const int A_PUT = 4;
const int A_SWITCH_ON = 5;
const int A_SWITCH_OFF = 6;
int[0,6] last_action = A_NONE;</declaration>
	<template>
		<name>Robot</name>
		<declaration>clock c_travel, cp;</declaration>
		<location id="r_out" x="0" y="0"><name x="-30" y="-34">AT_OUTPUT</name></location>
		<location id="r_picked" x="200" y="0"><name x="170" y="-34">PICKED</name></location>
		<location id="r_to_del" x="400" y="0"><name x="340" y="-34">MOVING_TO_DELIVERY</name></location>
		<location id="r_del" x="400" y="200"><name x="370" y="214">AT_DELIVERY</name></location>
		<location id="r_put" x="200" y="200"><name x="190" y="214">PUT</name></location>
		<location id="r_to_out" x="0" y="200"><name x="-60" y="214">MOVING_TO_OUTPUT</name></location>
		<init ref="r_to_out"/>
		<transition controllable="false">
			<source ref="r_picked"/><target ref="r_to_del"/>
			<label kind="assignment">last_action = A_MOVE</label>
			<label kind="comments">move</label>
		</transition>
		<transition controllable="false">
			<source ref="r_put"/><target ref="r_to_out"/>
			<label kind="assignment">last_action = A_MOVE</label>
			<label kind="comments">move</label>
		</transition>
		<transition controllable="false">
			<source ref="r_to_del"/><target ref="r_del"/>
			<label kind="guard">c_travel == 3</label>
			<label kind="assignment">c_travel = 0, cp = 0, last_action = A_ARRIVE</label>
			<label kind="comments">arrive</label>
		</transition>
		<transition controllable="false">
			<source ref="r_to_out"/><target ref="r_out"/>
			<label kind="guard">c_travel == 3</label>
			<label kind="assignment">c_travel = 0, cp = 0, last_action = A_ARRIVE</label>
			<label kind="comments">arrive</label>
		</transition>
		<transition controllable="false">
			<source ref="r_out"/><target ref="r_picked"/>
			<label kind="guard">cp == 1</label>
			<label kind="assignment">last_action = A_PICK</label>
			<label kind="comments">pick</label>
		</transition>
		<transition controllable="false">
			<source ref="r_del"/><target ref="r_put"/>
			<label kind="guard">cp == 1</label>
			<label kind="assignment">last_action = A_PUT</label>
			<label kind="comments">put</label>
		</transition>
	</template>
	<template>
		<name>Camera</name>
		<declaration>clock c_camera;</declaration>
		<location id="c_off" x="0" y="0"><name x="-40" y="-34">CAMERA_OFF</name></location>
		<location id="c_on" x="200" y="0"><name x="170" y="-34">CAMERA_ON</name></location>
		<init ref="c_off"/>
		<transition>
			<source ref="c_off"/><target ref="c_on"/>
			<label kind="guard">c_camera &gt;= 1</label>
			<label kind="assignment">c_camera = 0, last_action = A_SWITCH_ON</label>
			<label kind="comments">switch-on</label>
		</transition>
		<transition>
			<source ref="c_on"/><target ref="c_off"/>
			<label kind="guard">c_camera &gt;= 1 &amp;&amp; c_camera &lt;= 4</label>
			<label kind="assignment">c_camera = 0, last_action = A_SWITCH_OFF</label>
			<label kind="comments">switch-off</label>
		</transition>
	</template>
	<system>system Robot, Camera;</system>
</nta>
