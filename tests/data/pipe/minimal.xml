<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="demo" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="Idle">
 <graphics><position x="100.0" y="100.0"/></graphics>
 <name><value>Idle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Busy">
 <graphics><position x="300.0" y="100.0"/></graphics>
 <name><value>Busy</value></name>
 <initialMarking><value>Default,0</value></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="start">
 <graphics><position x="200.0" y="60.0"/></graphics>
 <name><value>start</value></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="finish">
 <graphics><position x="200.0" y="140.0"/></graphics>
 <name><value>finish</value></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="Idle to start" source="Idle" target="start"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="start to Busy" source="start" target="Busy"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Busy to finish" source="Busy" target="finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="finish to Idle" source="finish" target="Idle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
