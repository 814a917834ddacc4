<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.LeaveGoal">
 <graphics><position x="573.0" y="60.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="719.0" y="60.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="183.0" y="1600.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="363.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="363.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="218.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="240.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="148.0" y="500.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="364.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="108.0" y="720.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="643.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="925.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="895.0" y="830.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="665.0" y="830.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="657.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="495.0" y="830.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="258.0" y="830.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="218.0" y="1270.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="329.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="293.0" y="170.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="218.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="218.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="643.0" y="170.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="723.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="723.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="674.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="497.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="490.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="218.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="444.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="363.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="718.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="183.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="734.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="728.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="308.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="308.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="255.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="255.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="710.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="710.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="912.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="912.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="710.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="710.0" y="382.0" curvePoint="false"/>
 <arcpath id="008" x="535.0" y="326.0" curvePoint="false"/>
 <arcpath id="009" x="535.0" y="272.0" curvePoint="false"/>
 <arcpath id="010" x="311.0" y="216.0" curvePoint="false"/>
 <arcpath id="011" x="308.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="308.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="305.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="233.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="308.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="311.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="535.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="710.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="710.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="912.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="912.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="710.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="710.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="255.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="255.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="233.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="233.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="230.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="163.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="163.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="379.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="379.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="163.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="230.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="379.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="379.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="236.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="126.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="230.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="397.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="397.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="215.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="215.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="431.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="431.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="375.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="378.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="230.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="126.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="734.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="734.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="658.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="658.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="120.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="326.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="272.0" curvePoint="false"/>
 <arcpath id="010" x="655.0" y="216.0" curvePoint="false"/>
 <arcpath id="011" x="658.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="658.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="661.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="658.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="658.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="658.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="655.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="120.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="123.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="658.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="661.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="738.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="940.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="940.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="741.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="675.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="675.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="910.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="910.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="735.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="680.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="680.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="910.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="910.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="689.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="689.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="680.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="680.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="683.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="689.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="255.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="258.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="695.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="689.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="689.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="689.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="387.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="378.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="689.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="695.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="822.0" curvePoint="false"/>
 <arcpath id="004" x="258.0" y="766.0" curvePoint="false"/>
 <arcpath id="005" x="255.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="658.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="655.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="512.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="512.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="512.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="512.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="672.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="672.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="672.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="672.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="505.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="505.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="505.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="508.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="417.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="417.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="510.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="510.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="505.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="502.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="407.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="407.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="273.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="273.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="510.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="507.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="236.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="273.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="270.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="230.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="230.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="215.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="215.0" y="1152.0" curvePoint="false"/>
 <arcpath id="004" x="215.0" y="1096.0" curvePoint="false"/>
 <arcpath id="005" x="215.0" y="1042.0" curvePoint="false"/>
 <arcpath id="006" x="230.0" y="986.0" curvePoint="false"/>
 <arcpath id="007" x="233.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="369.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="378.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="230.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="215.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="215.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="215.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="215.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="230.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="233.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="510.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="513.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="459.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="459.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="273.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="276.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="453.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="459.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="255.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="252.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="652.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="652.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="465.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="459.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="459.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="459.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="381.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="378.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="459.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="465.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="652.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="652.0" y="822.0" curvePoint="false"/>
 <arcpath id="004" x="252.0" y="766.0" curvePoint="false"/>
 <arcpath id="005" x="255.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="378.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="375.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="378.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="378.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="375.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="378.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="378.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="381.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="378.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="378.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="378.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="375.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="236.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="378.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="381.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="730.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="733.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="344.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="344.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="733.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="733.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="733.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="736.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1180.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1180.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1180.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1180.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1180.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1180.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1180.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1180.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1180.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1180.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1180.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1180.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1180.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1180.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="1180.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="1180.0" y="272.0" curvePoint="false"/>
 <arcpath id="018" x="1180.0" y="216.0" curvePoint="false"/>
 <arcpath id="019" x="1180.0" y="162.0" curvePoint="false"/>
 <arcpath id="020" x="740.0" y="106.0" curvePoint="false"/>
 <arcpath id="021" x="734.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="733.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="733.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="344.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="344.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="378.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="378.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="201.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="198.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="588.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="588.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="195.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="198.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to plan.done" source="LeaveGoal.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="198.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="198.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="198.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="198.0" y="1615.0" curvePoint="false"/>
</arc>
</net>
</pnml>
