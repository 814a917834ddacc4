<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Back.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.Back.DefenderTask">
 <graphics><position x="68.0" y="60.0"/></graphics>
 <name><value>task.Back.DefenderTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.begin">
 <graphics><position x="1203.0" y="178.0"/></graphics>
 <name><value>Back.DefenderTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.DefHasBall.held">
 <graphics><position x="1726.0" y="508.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="3363.0" y="948.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.PlayTheBall">
 <graphics><position x="108.0" y="728.0"/></graphics>
 <name><value>task.Back.PlayTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.begin">
 <graphics><position x="1558.0" y="728.0"/></graphics>
 <name><value>Back.PlayTheBall.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.end">
 <graphics><position x="1203.0" y="2598.0"/></graphics>
 <name><value>Back.PlayTheBall.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.PassBack.taken">
 <graphics><position x="1398.0" y="1058.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.PassBackToKeeper">
 <graphics><position x="1347.0" y="1388.0"/></graphics>
 <name><value>action.Back.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassBackToKeeper.running">
 <graphics><position x="1601.0" y="1388.0"/></graphics>
 <name><value>Back.PlayTheBall.PassBackToKeeper.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="873.0" y="948.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.Clear.taken">
 <graphics><position x="943.0" y="1058.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.after.ClearBallUpfield">
 <graphics><position x="908.0" y="1718.0"/></graphics>
 <name><value>Back.PlayTheBall.after.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.ClearBallUpfield">
 <graphics><position x="758.0" y="1388.0"/></graphics>
 <name><value>action.Back.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.ClearBallUpfield.running">
 <graphics><position x="1002.0" y="1388.0"/></graphics>
 <name><value>Back.PlayTheBall.ClearBallUpfield.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="643.0" y="1608.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.ReleaseBall">
 <graphics><position x="3088.0" y="1938.0"/></graphics>
 <name><value>task.Back.ReleaseBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.begin">
 <graphics><position x="2886.0" y="1938.0"/></graphics>
 <name><value>Back.ReleaseBall.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.end">
 <graphics><position x="2811.0" y="2378.0"/></graphics>
 <name><value>Back.ReleaseBall.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.LetBallGo">
 <graphics><position x="2977.0" y="2158.0"/></graphics>
 <name><value>action.Back.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.LetBallGo.running">
 <graphics><position x="2691.0" y="2158.0"/></graphics>
 <name><value>Back.ReleaseBall.LetBallGo.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held">
 <graphics><position x="2080.0" y="508.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="68.0" y="398.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.GetOpen">
 <graphics><position x="1377.0" y="728.0"/></graphics>
 <name><value>action.Back.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.GetOpen.running">
 <graphics><position x="1098.0" y="728.0"/></graphics>
 <name><value>Back.DefenderTask.GetOpen.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="228.0" y="398.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held">
 <graphics><position x="468.0" y="508.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1483.0" y="398.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.Engage">
 <graphics><position x="3818.0" y="728.0"/></graphics>
 <name><value>task.Back.Engage</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.begin">
 <graphics><position x="3528.0" y="728.0"/></graphics>
 <name><value>Back.Engage.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.end">
 <graphics><position x="3748.0" y="1938.0"/></graphics>
 <name><value>Back.Engage.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.after.MarkAttacker">
 <graphics><position x="3448.0" y="1388.0"/></graphics>
 <name><value>Back.Engage.after.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.MarkAttacker">
 <graphics><position x="3573.0" y="1058.0"/></graphics>
 <name><value>action.Back.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.MarkAttacker.running">
 <graphics><position x="3789.0" y="1058.0"/></graphics>
 <name><value>Back.Engage.MarkAttacker.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="3748.0" y="1278.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1650.0" y="398.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.TackleAttacker">
 <graphics><position x="3818.0" y="1718.0"/></graphics>
 <name><value>action.Back.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.TackleAttacker.running">
 <graphics><position x="3448.0" y="1718.0"/></graphics>
 <name><value>Back.Engage.TackleAttacker.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="3901.0" y="1278.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held">
 <graphics><position x="1083.0" y="508.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.HoldZone">
 <graphics><position x="839.0" y="728.0"/></graphics>
 <name><value>action.Back.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.HoldZone.running">
 <graphics><position x="553.0" y="728.0"/></graphics>
 <name><value>Back.DefenderTask.HoldZone.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Back.DefenderTask.when.DefHasBall">
 <graphics><position x="218.0" y="288.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.PlayTheBall">
 <graphics><position x="991.0" y="618.0"/></graphics>
 <name><value>Back.DefenderTask.call.PlayTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.PassBack">
 <graphics><position x="1607.0" y="838.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.PassBackToKeeper">
 <graphics><position x="1398.0" y="1168.0"/></graphics>
 <name><value>Back.PlayTheBall.start.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.PassBackToKeeper">
 <graphics><position x="1435.0" y="1498.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.Clear">
 <graphics><position x="1063.0" y="838.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.ClearBallUpfield">
 <graphics><position x="943.0" y="1168.0"/></graphics>
 <name><value>Back.PlayTheBall.start.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield">
 <graphics><position x="793.0" y="1498.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield_2">
 <graphics><position x="1107.0" y="1498.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.call.ReleaseBall">
 <graphics><position x="908.0" y="1828.0"/></graphics>
 <name><value>Back.PlayTheBall.call.ReleaseBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.start.LetBallGo">
 <graphics><position x="2886.0" y="2048.0"/></graphics>
 <name><value>Back.ReleaseBall.start.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.stop.LetBallGo">
 <graphics><position x="2811.0" y="2268.0"/></graphics>
 <name><value>Back.ReleaseBall.stop.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.finish">
 <graphics><position x="2886.0" y="2488.0"/></graphics>
 <name><value>Back.ReleaseBall.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.finish">
 <graphics><position x="1238.0" y="2708.0"/></graphics>
 <name><value>Back.PlayTheBall.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall">
 <graphics><position x="1286.0" y="288.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.GetOpen">
 <graphics><position x="1348.0" y="618.0"/></graphics>
 <name><value>Back.DefenderTask.start.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.GetOpen">
 <graphics><position x="1349.0" y="838.0"/></graphics>
 <name><value>Back.DefenderTask.stop.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea">
 <graphics><position x="1712.0" y="288.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.Engage">
 <graphics><position x="468.0" y="618.0"/></graphics>
 <name><value>Back.DefenderTask.call.Engage</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.MarkAttacker">
 <graphics><position x="3608.0" y="838.0"/></graphics>
 <name><value>Back.Engage.start.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker">
 <graphics><position x="3678.0" y="1168.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker_2">
 <graphics><position x="3413.0" y="1168.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.TackleAttacker">
 <graphics><position x="3448.0" y="1498.0"/></graphics>
 <name><value>Back.Engage.start.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker">
 <graphics><position x="3713.0" y="1828.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker_2">
 <graphics><position x="3978.0" y="1828.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.finish">
 <graphics><position x="3893.0" y="2048.0"/></graphics>
 <name><value>Back.Engage.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea">
 <graphics><position x="678.0" y="288.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.HoldZone">
 <graphics><position x="719.0" y="618.0"/></graphics>
 <name><value>Back.DefenderTask.start.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone">
 <graphics><position x="1914.0" y="838.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_2">
 <graphics><position x="183.0" y="838.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_3">
 <graphics><position x="462.0" y="838.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.DefHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="193.0" curvePoint="false"/>
 <arcpath id="001" x="1206.0" y="224.0" curvePoint="false"/>
 <arcpath id="002" x="233.0" y="280.0" curvePoint="false"/>
 <arcpath id="003" x="233.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderTask.when.DefHasBall" source="Back.DefHasBall" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3378.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="3381.0" y="940.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="884.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="830.0" curvePoint="false"/>
 <arcpath id="004" x="310.0" y="774.0" curvePoint="false"/>
 <arcpath id="005" x="310.0" y="720.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="664.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="610.0" curvePoint="false"/>
 <arcpath id="008" x="145.0" y="554.0" curvePoint="false"/>
 <arcpath id="009" x="145.0" y="500.0" curvePoint="false"/>
 <arcpath id="010" x="413.0" y="444.0" curvePoint="false"/>
 <arcpath id="011" x="413.0" y="390.0" curvePoint="false"/>
 <arcpath id="012" x="230.0" y="334.0" curvePoint="false"/>
 <arcpath id="013" x="233.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefenderTask.when.DefHasBall.held" source="Back.DefenderTask.when.DefHasBall" target="Back.DefenderTask.when.DefHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="715.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="715.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="1741.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="1741.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefHasBall" source="Back.DefenderTask.when.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="233.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="230.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="413.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="413.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="554.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="610.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="664.0" curvePoint="false"/>
 <arcpath id="008" x="310.0" y="720.0" curvePoint="false"/>
 <arcpath id="009" x="310.0" y="774.0" curvePoint="false"/>
 <arcpath id="010" x="738.0" y="830.0" curvePoint="false"/>
 <arcpath id="011" x="738.0" y="884.0" curvePoint="false"/>
 <arcpath id="012" x="3381.0" y="940.0" curvePoint="false"/>
 <arcpath id="013" x="3378.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall.held to Back.DefenderTask.call.PlayTheBall" source="Back.DefenderTask.when.DefHasBall.held" target="Back.DefenderTask.call.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1741.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="1741.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="1006.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="1006.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.PlayTheBall to task.Back.PlayTheBall" source="Back.DefenderTask.call.PlayTheBall" target="task.Back.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1006.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="1003.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="123.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.PlayTheBall to Back.PlayTheBall.begin" source="Back.DefenderTask.call.PlayTheBall" target="Back.PlayTheBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1006.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="1009.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="1573.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="1573.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.PassBack" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.PassBack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1573.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="1576.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1622.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1622.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack to Back.PlayTheBall.PassOrClear.PassBack.taken" source="Back.PlayTheBall.PassOrClear.PassBack" target="Back.PlayTheBall.PassOrClear.PassBack.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1622.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1622.0" y="884.0" curvePoint="false"/>
 <arcpath id="002" x="1395.0" y="940.0" curvePoint="false"/>
 <arcpath id="003" x="1395.0" y="994.0" curvePoint="false"/>
 <arcpath id="004" x="1413.0" y="1050.0" curvePoint="false"/>
 <arcpath id="005" x="1413.0" y="1073.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack.taken to Back.PlayTheBall.start.PassBackToKeeper" source="Back.PlayTheBall.PassOrClear.PassBack.taken" target="Back.PlayTheBall.start.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1413.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="1413.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="1413.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="1413.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to action.Back.PassBackToKeeper" source="Back.PlayTheBall.start.PassBackToKeeper" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1413.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="1410.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="1200.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="1200.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="1362.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="1362.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to Back.PlayTheBall.PassBackToKeeper.running" source="Back.PlayTheBall.start.PassBackToKeeper" target="Back.PlayTheBall.PassBackToKeeper.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1413.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="1416.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="1395.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="1395.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="1616.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="1616.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="action.Back.PassBackToKeeper to Back.PlayTheBall.stop.PassBackToKeeper" source="action.Back.PassBackToKeeper" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1362.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="1362.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="1444.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="1450.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassBackToKeeper.running to Back.PlayTheBall.stop.PassBackToKeeper" source="Back.PlayTheBall.PassBackToKeeper.running" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1616.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="1616.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="1456.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="1450.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.PassBackToKeeper" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="894.0" y="994.0" curvePoint="false"/>
 <arcpath id="002" x="1278.0" y="1050.0" curvePoint="false"/>
 <arcpath id="003" x="1278.0" y="1104.0" curvePoint="false"/>
 <arcpath id="004" x="1271.0" y="1160.0" curvePoint="false"/>
 <arcpath id="005" x="1271.0" y="1214.0" curvePoint="false"/>
 <arcpath id="006" x="1270.0" y="1270.0" curvePoint="false"/>
 <arcpath id="007" x="1270.0" y="1324.0" curvePoint="false"/>
 <arcpath id="008" x="1588.0" y="1380.0" curvePoint="false"/>
 <arcpath id="009" x="1588.0" y="1434.0" curvePoint="false"/>
 <arcpath id="010" x="1450.0" y="1490.0" curvePoint="false"/>
 <arcpath id="011" x="1450.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to Back.PlayTheBall.end" source="Back.PlayTheBall.stop.PassBackToKeeper" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1450.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="1450.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="1270.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="1270.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="1270.0" y="1710.0" curvePoint="false"/>
 <arcpath id="005" x="1270.0" y="1764.0" curvePoint="false"/>
 <arcpath id="006" x="1270.0" y="1820.0" curvePoint="false"/>
 <arcpath id="007" x="1270.0" y="1874.0" curvePoint="false"/>
 <arcpath id="008" x="1270.0" y="1930.0" curvePoint="false"/>
 <arcpath id="009" x="1270.0" y="1984.0" curvePoint="false"/>
 <arcpath id="010" x="1270.0" y="2040.0" curvePoint="false"/>
 <arcpath id="011" x="1270.0" y="2094.0" curvePoint="false"/>
 <arcpath id="012" x="1270.0" y="2150.0" curvePoint="false"/>
 <arcpath id="013" x="1270.0" y="2204.0" curvePoint="false"/>
 <arcpath id="014" x="1270.0" y="2260.0" curvePoint="false"/>
 <arcpath id="015" x="1270.0" y="2314.0" curvePoint="false"/>
 <arcpath id="016" x="1270.0" y="2370.0" curvePoint="false"/>
 <arcpath id="017" x="1270.0" y="2424.0" curvePoint="false"/>
 <arcpath id="018" x="1270.0" y="2480.0" curvePoint="false"/>
 <arcpath id="019" x="1270.0" y="2534.0" curvePoint="false"/>
 <arcpath id="020" x="1215.0" y="2590.0" curvePoint="false"/>
 <arcpath id="021" x="1218.0" y="2613.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.PassBackToKeeper" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1450.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="1450.0" y="1490.0" curvePoint="false"/>
 <arcpath id="002" x="1588.0" y="1434.0" curvePoint="false"/>
 <arcpath id="003" x="1588.0" y="1380.0" curvePoint="false"/>
 <arcpath id="004" x="1270.0" y="1324.0" curvePoint="false"/>
 <arcpath id="005" x="1270.0" y="1270.0" curvePoint="false"/>
 <arcpath id="006" x="1271.0" y="1214.0" curvePoint="false"/>
 <arcpath id="007" x="1271.0" y="1160.0" curvePoint="false"/>
 <arcpath id="008" x="1278.0" y="1104.0" curvePoint="false"/>
 <arcpath id="009" x="1278.0" y="1050.0" curvePoint="false"/>
 <arcpath id="010" x="894.0" y="994.0" curvePoint="false"/>
 <arcpath id="011" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.Clear" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.Clear"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1573.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="1570.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1078.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1078.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear to Back.PlayTheBall.PassOrClear.Clear.taken" source="Back.PlayTheBall.PassOrClear.Clear" target="Back.PlayTheBall.PassOrClear.Clear.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1078.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1078.0" y="884.0" curvePoint="false"/>
 <arcpath id="002" x="1060.0" y="940.0" curvePoint="false"/>
 <arcpath id="003" x="1060.0" y="994.0" curvePoint="false"/>
 <arcpath id="004" x="958.0" y="1050.0" curvePoint="false"/>
 <arcpath id="005" x="958.0" y="1073.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear.taken to Back.PlayTheBall.start.ClearBallUpfield" source="Back.PlayTheBall.PassOrClear.Clear.taken" target="Back.PlayTheBall.start.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="958.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="958.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="958.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="958.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to action.Back.ClearBallUpfield" source="Back.PlayTheBall.start.ClearBallUpfield" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="958.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="955.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="755.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="755.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="773.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="773.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to Back.PlayTheBall.ClearBallUpfield.running" source="Back.PlayTheBall.start.ClearBallUpfield" target="Back.PlayTheBall.ClearBallUpfield.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="958.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="961.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="975.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="975.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="1017.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="1017.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="773.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="770.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="805.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="808.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1017.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="1014.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="811.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="808.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to Back.PlayTheBall.stop.ClearBallUpfield" source="BallInOffGoal" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="658.0" y="1623.0" curvePoint="false"/>
 <arcpath id="001" x="658.0" y="1600.0" curvePoint="false"/>
 <arcpath id="002" x="805.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="808.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="808.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="811.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="926.0" y="1710.0" curvePoint="false"/>
 <arcpath id="005" x="923.0" y="1733.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to BallInOffGoal" source="Back.PlayTheBall.stop.ClearBallUpfield" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="808.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="805.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="658.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="658.0" y="1623.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield_2" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="773.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="776.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="1116.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="1122.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield_2" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1017.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="1020.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="1122.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="1122.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.ClearBallUpfield_2" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="888.0" y="994.0" curvePoint="false"/>
 <arcpath id="002" x="1268.0" y="1050.0" curvePoint="false"/>
 <arcpath id="003" x="1268.0" y="1104.0" curvePoint="false"/>
 <arcpath id="004" x="1261.0" y="1160.0" curvePoint="false"/>
 <arcpath id="005" x="1261.0" y="1214.0" curvePoint="false"/>
 <arcpath id="006" x="1130.0" y="1270.0" curvePoint="false"/>
 <arcpath id="007" x="1130.0" y="1324.0" curvePoint="false"/>
 <arcpath id="008" x="1334.0" y="1380.0" curvePoint="false"/>
 <arcpath id="009" x="1334.0" y="1434.0" curvePoint="false"/>
 <arcpath id="010" x="1128.0" y="1490.0" curvePoint="false"/>
 <arcpath id="011" x="1122.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1122.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="1122.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="870.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="870.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="920.0" y="1710.0" curvePoint="false"/>
 <arcpath id="005" x="923.0" y="1733.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1122.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="1128.0" y="1490.0" curvePoint="false"/>
 <arcpath id="002" x="1334.0" y="1434.0" curvePoint="false"/>
 <arcpath id="003" x="1334.0" y="1380.0" curvePoint="false"/>
 <arcpath id="004" x="1130.0" y="1324.0" curvePoint="false"/>
 <arcpath id="005" x="1130.0" y="1270.0" curvePoint="false"/>
 <arcpath id="006" x="1261.0" y="1214.0" curvePoint="false"/>
 <arcpath id="007" x="1261.0" y="1160.0" curvePoint="false"/>
 <arcpath id="008" x="1268.0" y="1104.0" curvePoint="false"/>
 <arcpath id="009" x="1268.0" y="1050.0" curvePoint="false"/>
 <arcpath id="010" x="888.0" y="994.0" curvePoint="false"/>
 <arcpath id="011" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.after.ClearBallUpfield to Back.PlayTheBall.call.ReleaseBall" source="Back.PlayTheBall.after.ClearBallUpfield" target="Back.PlayTheBall.call.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="1733.0" curvePoint="false"/>
 <arcpath id="001" x="923.0" y="1764.0" curvePoint="false"/>
 <arcpath id="002" x="923.0" y="1820.0" curvePoint="false"/>
 <arcpath id="003" x="923.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to task.Back.ReleaseBall" source="Back.PlayTheBall.call.ReleaseBall" target="task.Back.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="926.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="3103.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="3103.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to Back.ReleaseBall.begin" source="Back.PlayTheBall.call.ReleaseBall" target="Back.ReleaseBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="920.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="2901.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="2901.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.begin to Back.ReleaseBall.start.LetBallGo" source="Back.ReleaseBall.begin" target="Back.ReleaseBall.start.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2901.0" y="1953.0" curvePoint="false"/>
 <arcpath id="001" x="2901.0" y="1984.0" curvePoint="false"/>
 <arcpath id="002" x="2901.0" y="2040.0" curvePoint="false"/>
 <arcpath id="003" x="2901.0" y="2063.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.start.LetBallGo to action.Back.LetBallGo" source="Back.ReleaseBall.start.LetBallGo" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2901.0" y="2063.0" curvePoint="false"/>
 <arcpath id="001" x="2904.0" y="2094.0" curvePoint="false"/>
 <arcpath id="002" x="2992.0" y="2150.0" curvePoint="false"/>
 <arcpath id="003" x="2992.0" y="2173.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.start.LetBallGo to Back.ReleaseBall.LetBallGo.running" source="Back.ReleaseBall.start.LetBallGo" target="Back.ReleaseBall.LetBallGo.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2901.0" y="2063.0" curvePoint="false"/>
 <arcpath id="001" x="2898.0" y="2094.0" curvePoint="false"/>
 <arcpath id="002" x="2706.0" y="2150.0" curvePoint="false"/>
 <arcpath id="003" x="2706.0" y="2173.0" curvePoint="false"/>
</arc>
<arc id="action.Back.LetBallGo to Back.ReleaseBall.stop.LetBallGo" source="action.Back.LetBallGo" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2992.0" y="2173.0" curvePoint="false"/>
 <arcpath id="001" x="2992.0" y="2204.0" curvePoint="false"/>
 <arcpath id="002" x="2832.0" y="2260.0" curvePoint="false"/>
 <arcpath id="003" x="2826.0" y="2283.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.LetBallGo.running to Back.ReleaseBall.stop.LetBallGo" source="Back.ReleaseBall.LetBallGo.running" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2706.0" y="2173.0" curvePoint="false"/>
 <arcpath id="001" x="2706.0" y="2204.0" curvePoint="false"/>
 <arcpath id="002" x="2826.0" y="2260.0" curvePoint="false"/>
 <arcpath id="003" x="2826.0" y="2283.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.ReleaseBall.stop.LetBallGo" source="NOT_Back.DefHasBall" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="882.0" y="994.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="1050.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="1104.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="1160.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="1214.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="1270.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="1324.0" curvePoint="false"/>
 <arcpath id="008" x="145.0" y="1380.0" curvePoint="false"/>
 <arcpath id="009" x="145.0" y="1434.0" curvePoint="false"/>
 <arcpath id="010" x="145.0" y="1490.0" curvePoint="false"/>
 <arcpath id="011" x="145.0" y="1544.0" curvePoint="false"/>
 <arcpath id="012" x="145.0" y="1600.0" curvePoint="false"/>
 <arcpath id="013" x="145.0" y="1654.0" curvePoint="false"/>
 <arcpath id="014" x="145.0" y="1710.0" curvePoint="false"/>
 <arcpath id="015" x="145.0" y="1764.0" curvePoint="false"/>
 <arcpath id="016" x="145.0" y="1820.0" curvePoint="false"/>
 <arcpath id="017" x="145.0" y="1874.0" curvePoint="false"/>
 <arcpath id="018" x="145.0" y="1930.0" curvePoint="false"/>
 <arcpath id="019" x="145.0" y="1984.0" curvePoint="false"/>
 <arcpath id="020" x="145.0" y="2040.0" curvePoint="false"/>
 <arcpath id="021" x="145.0" y="2094.0" curvePoint="false"/>
 <arcpath id="022" x="145.0" y="2150.0" curvePoint="false"/>
 <arcpath id="023" x="145.0" y="2204.0" curvePoint="false"/>
 <arcpath id="024" x="2820.0" y="2260.0" curvePoint="false"/>
 <arcpath id="025" x="2826.0" y="2283.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to Back.ReleaseBall.end" source="Back.ReleaseBall.stop.LetBallGo" target="Back.ReleaseBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2826.0" y="2283.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="2314.0" curvePoint="false"/>
 <arcpath id="002" x="2826.0" y="2370.0" curvePoint="false"/>
 <arcpath id="003" x="2826.0" y="2393.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to NOT_Back.DefHasBall" source="Back.ReleaseBall.stop.LetBallGo" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2826.0" y="2283.0" curvePoint="false"/>
 <arcpath id="001" x="2820.0" y="2260.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="2204.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="2150.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="2094.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="2040.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="1984.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="1930.0" curvePoint="false"/>
 <arcpath id="008" x="145.0" y="1874.0" curvePoint="false"/>
 <arcpath id="009" x="145.0" y="1820.0" curvePoint="false"/>
 <arcpath id="010" x="145.0" y="1764.0" curvePoint="false"/>
 <arcpath id="011" x="145.0" y="1710.0" curvePoint="false"/>
 <arcpath id="012" x="145.0" y="1654.0" curvePoint="false"/>
 <arcpath id="013" x="145.0" y="1600.0" curvePoint="false"/>
 <arcpath id="014" x="145.0" y="1544.0" curvePoint="false"/>
 <arcpath id="015" x="145.0" y="1490.0" curvePoint="false"/>
 <arcpath id="016" x="145.0" y="1434.0" curvePoint="false"/>
 <arcpath id="017" x="145.0" y="1380.0" curvePoint="false"/>
 <arcpath id="018" x="145.0" y="1324.0" curvePoint="false"/>
 <arcpath id="019" x="145.0" y="1270.0" curvePoint="false"/>
 <arcpath id="020" x="145.0" y="1214.0" curvePoint="false"/>
 <arcpath id="021" x="145.0" y="1160.0" curvePoint="false"/>
 <arcpath id="022" x="145.0" y="1104.0" curvePoint="false"/>
 <arcpath id="023" x="145.0" y="1050.0" curvePoint="false"/>
 <arcpath id="024" x="882.0" y="994.0" curvePoint="false"/>
 <arcpath id="025" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.end to Back.ReleaseBall.finish" source="Back.ReleaseBall.end" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2826.0" y="2393.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="2424.0" curvePoint="false"/>
 <arcpath id="002" x="2898.0" y="2480.0" curvePoint="false"/>
 <arcpath id="003" x="2901.0" y="2503.0" curvePoint="false"/>
</arc>
<arc id="task.Back.ReleaseBall to Back.ReleaseBall.finish" source="task.Back.ReleaseBall" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3103.0" y="1953.0" curvePoint="false"/>
 <arcpath id="001" x="3103.0" y="1984.0" curvePoint="false"/>
 <arcpath id="002" x="3155.0" y="2040.0" curvePoint="false"/>
 <arcpath id="003" x="3155.0" y="2094.0" curvePoint="false"/>
 <arcpath id="004" x="3169.0" y="2150.0" curvePoint="false"/>
 <arcpath id="005" x="3169.0" y="2204.0" curvePoint="false"/>
 <arcpath id="006" x="3073.0" y="2260.0" curvePoint="false"/>
 <arcpath id="007" x="3073.0" y="2314.0" curvePoint="false"/>
 <arcpath id="008" x="2996.0" y="2370.0" curvePoint="false"/>
 <arcpath id="009" x="2996.0" y="2424.0" curvePoint="false"/>
 <arcpath id="010" x="2904.0" y="2480.0" curvePoint="false"/>
 <arcpath id="011" x="2901.0" y="2503.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.finish to Back.PlayTheBall.end" source="Back.ReleaseBall.finish" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2901.0" y="2503.0" curvePoint="false"/>
 <arcpath id="001" x="2901.0" y="2534.0" curvePoint="false"/>
 <arcpath id="002" x="1221.0" y="2590.0" curvePoint="false"/>
 <arcpath id="003" x="1218.0" y="2613.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.end to Back.PlayTheBall.finish" source="Back.PlayTheBall.end" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="2613.0" curvePoint="false"/>
 <arcpath id="001" x="1218.0" y="2644.0" curvePoint="false"/>
 <arcpath id="002" x="1253.0" y="2700.0" curvePoint="false"/>
 <arcpath id="003" x="1253.0" y="2723.0" curvePoint="false"/>
</arc>
<arc id="task.Back.PlayTheBall to Back.PlayTheBall.finish" source="task.Back.PlayTheBall" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="884.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="940.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="994.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="1050.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="1104.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="1160.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="1214.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="1270.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="1324.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="1380.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="1434.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1490.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1544.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1600.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1654.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="1710.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="1764.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="1820.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="1874.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="1930.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="1984.0" curvePoint="false"/>
 <arcpath id="024" x="105.0" y="2040.0" curvePoint="false"/>
 <arcpath id="025" x="105.0" y="2094.0" curvePoint="false"/>
 <arcpath id="026" x="105.0" y="2150.0" curvePoint="false"/>
 <arcpath id="027" x="105.0" y="2204.0" curvePoint="false"/>
 <arcpath id="028" x="105.0" y="2260.0" curvePoint="false"/>
 <arcpath id="029" x="105.0" y="2314.0" curvePoint="false"/>
 <arcpath id="030" x="105.0" y="2370.0" curvePoint="false"/>
 <arcpath id="031" x="105.0" y="2424.0" curvePoint="false"/>
 <arcpath id="032" x="105.0" y="2480.0" curvePoint="false"/>
 <arcpath id="033" x="105.0" y="2534.0" curvePoint="false"/>
 <arcpath id="034" x="105.0" y="2590.0" curvePoint="false"/>
 <arcpath id="035" x="105.0" y="2644.0" curvePoint="false"/>
 <arcpath id="036" x="1247.0" y="2700.0" curvePoint="false"/>
 <arcpath id="037" x="1253.0" y="2723.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.finish to Back.DefenderTask.begin" source="Back.PlayTheBall.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1253.0" y="2723.0" curvePoint="false"/>
 <arcpath id="001" x="1259.0" y="2700.0" curvePoint="false"/>
 <arcpath id="002" x="2598.0" y="2644.0" curvePoint="false"/>
 <arcpath id="003" x="2598.0" y="2590.0" curvePoint="false"/>
 <arcpath id="004" x="2598.0" y="2534.0" curvePoint="false"/>
 <arcpath id="005" x="2598.0" y="2480.0" curvePoint="false"/>
 <arcpath id="006" x="2598.0" y="2424.0" curvePoint="false"/>
 <arcpath id="007" x="2598.0" y="2370.0" curvePoint="false"/>
 <arcpath id="008" x="2598.0" y="2314.0" curvePoint="false"/>
 <arcpath id="009" x="2598.0" y="2260.0" curvePoint="false"/>
 <arcpath id="010" x="2598.0" y="2204.0" curvePoint="false"/>
 <arcpath id="011" x="2598.0" y="2150.0" curvePoint="false"/>
 <arcpath id="012" x="2598.0" y="2094.0" curvePoint="false"/>
 <arcpath id="013" x="2598.0" y="2040.0" curvePoint="false"/>
 <arcpath id="014" x="2598.0" y="1984.0" curvePoint="false"/>
 <arcpath id="015" x="2598.0" y="1930.0" curvePoint="false"/>
 <arcpath id="016" x="2598.0" y="1874.0" curvePoint="false"/>
 <arcpath id="017" x="2598.0" y="1820.0" curvePoint="false"/>
 <arcpath id="018" x="2598.0" y="1764.0" curvePoint="false"/>
 <arcpath id="019" x="2598.0" y="1710.0" curvePoint="false"/>
 <arcpath id="020" x="2598.0" y="1654.0" curvePoint="false"/>
 <arcpath id="021" x="2598.0" y="1600.0" curvePoint="false"/>
 <arcpath id="022" x="2598.0" y="1544.0" curvePoint="false"/>
 <arcpath id="023" x="2598.0" y="1490.0" curvePoint="false"/>
 <arcpath id="024" x="2598.0" y="1434.0" curvePoint="false"/>
 <arcpath id="025" x="2598.0" y="1380.0" curvePoint="false"/>
 <arcpath id="026" x="2598.0" y="1324.0" curvePoint="false"/>
 <arcpath id="027" x="2598.0" y="1270.0" curvePoint="false"/>
 <arcpath id="028" x="2598.0" y="1214.0" curvePoint="false"/>
 <arcpath id="029" x="2598.0" y="1160.0" curvePoint="false"/>
 <arcpath id="030" x="2598.0" y="1104.0" curvePoint="false"/>
 <arcpath id="031" x="2598.0" y="1050.0" curvePoint="false"/>
 <arcpath id="032" x="2598.0" y="994.0" curvePoint="false"/>
 <arcpath id="033" x="2598.0" y="940.0" curvePoint="false"/>
 <arcpath id="034" x="2598.0" y="884.0" curvePoint="false"/>
 <arcpath id="035" x="2598.0" y="830.0" curvePoint="false"/>
 <arcpath id="036" x="2598.0" y="774.0" curvePoint="false"/>
 <arcpath id="037" x="2598.0" y="720.0" curvePoint="false"/>
 <arcpath id="038" x="2598.0" y="664.0" curvePoint="false"/>
 <arcpath id="039" x="2598.0" y="610.0" curvePoint="false"/>
 <arcpath id="040" x="2598.0" y="554.0" curvePoint="false"/>
 <arcpath id="041" x="2598.0" y="500.0" curvePoint="false"/>
 <arcpath id="042" x="2598.0" y="444.0" curvePoint="false"/>
 <arcpath id="043" x="2598.0" y="390.0" curvePoint="false"/>
 <arcpath id="044" x="2598.0" y="334.0" curvePoint="false"/>
 <arcpath id="045" x="2598.0" y="280.0" curvePoint="false"/>
 <arcpath id="046" x="2598.0" y="248.0" curvePoint="false"/>
 <arcpath id="047" x="1230.0" y="248.0" curvePoint="false"/>
 <arcpath id="048" x="1230.0" y="224.0" curvePoint="false"/>
 <arcpath id="049" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="193.0" curvePoint="false"/>
 <arcpath id="001" x="1211.3333333333333" y="224.0" curvePoint="false"/>
 <arcpath id="002" x="1301.0" y="280.0" curvePoint="false"/>
 <arcpath id="003" x="1301.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="894.0" y="940.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="884.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="830.0" curvePoint="false"/>
 <arcpath id="004" x="1044.0" y="774.0" curvePoint="false"/>
 <arcpath id="005" x="1044.0" y="720.0" curvePoint="false"/>
 <arcpath id="006" x="1294.0" y="664.0" curvePoint="false"/>
 <arcpath id="007" x="1294.0" y="610.0" curvePoint="false"/>
 <arcpath id="008" x="1294.0" y="566.0" curvePoint="false"/>
 <arcpath id="009" x="2057.0" y="566.0" curvePoint="false"/>
 <arcpath id="010" x="2057.0" y="554.0" curvePoint="false"/>
 <arcpath id="011" x="2057.0" y="500.0" curvePoint="false"/>
 <arcpath id="012" x="1165.0" y="444.0" curvePoint="false"/>
 <arcpath id="013" x="1165.0" y="390.0" curvePoint="false"/>
 <arcpath id="014" x="1301.0" y="334.0" curvePoint="false"/>
 <arcpath id="015" x="1301.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="1295.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="1301.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1301.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1307.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="2095.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="2095.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1301.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1301.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1165.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="2057.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="2057.0" y="554.0" curvePoint="false"/>
 <arcpath id="006" x="2057.0" y="566.0" curvePoint="false"/>
 <arcpath id="007" x="1294.0" y="566.0" curvePoint="false"/>
 <arcpath id="008" x="1294.0" y="610.0" curvePoint="false"/>
 <arcpath id="009" x="1294.0" y="664.0" curvePoint="false"/>
 <arcpath id="010" x="1044.0" y="720.0" curvePoint="false"/>
 <arcpath id="011" x="1044.0" y="774.0" curvePoint="false"/>
 <arcpath id="012" x="940.0" y="830.0" curvePoint="false"/>
 <arcpath id="013" x="940.0" y="884.0" curvePoint="false"/>
 <arcpath id="014" x="894.0" y="940.0" curvePoint="false"/>
 <arcpath id="015" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1301.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1295.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held to Back.DefenderTask.start.GetOpen" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" target="Back.DefenderTask.start.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2095.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="2095.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="1363.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="1363.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.GetOpen to action.Back.GetOpen" source="Back.DefenderTask.start.GetOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="1366.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="1392.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="1392.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.GetOpen to Back.DefenderTask.GetOpen.running" source="Back.DefenderTask.start.GetOpen" target="Back.DefenderTask.GetOpen.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="1360.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="1113.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="1113.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="action.Back.GetOpen to Back.DefenderTask.stop.GetOpen" source="action.Back.GetOpen" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1392.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="1392.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1367.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1364.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.GetOpen.running to Back.DefenderTask.stop.GetOpen" source="Back.DefenderTask.GetOpen.running" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1113.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="1113.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1361.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1364.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.stop.GetOpen" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="243.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="2067.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="2067.0" y="554.0" curvePoint="false"/>
 <arcpath id="004" x="2067.0" y="570.0" curvePoint="false"/>
 <arcpath id="005" x="1305.0" y="570.0" curvePoint="false"/>
 <arcpath id="006" x="1305.0" y="610.0" curvePoint="false"/>
 <arcpath id="007" x="1305.0" y="664.0" curvePoint="false"/>
 <arcpath id="008" x="1054.0" y="720.0" curvePoint="false"/>
 <arcpath id="009" x="1054.0" y="774.0" curvePoint="false"/>
 <arcpath id="010" x="1355.0" y="830.0" curvePoint="false"/>
 <arcpath id="011" x="1364.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.GetOpen to Back.DefenderTask.begin" source="Back.DefenderTask.stop.GetOpen" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1364.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1373.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="2548.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="2548.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="2548.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="2548.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="2548.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="2548.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="2548.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="2548.0" y="390.0" curvePoint="false"/>
 <arcpath id="010" x="2548.0" y="334.0" curvePoint="false"/>
 <arcpath id="011" x="2548.0" y="280.0" curvePoint="false"/>
 <arcpath id="012" x="2548.0" y="228.0" curvePoint="false"/>
 <arcpath id="013" x="1216.6666666666667" y="228.0" curvePoint="false"/>
 <arcpath id="014" x="1216.6666666666667" y="224.0" curvePoint="false"/>
 <arcpath id="015" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.GetOpen to NOT_Keeper.GKHasBall" source="Back.DefenderTask.stop.GetOpen" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1364.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1355.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="1054.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="1054.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="1305.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="1305.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="1305.0" y="570.0" curvePoint="false"/>
 <arcpath id="007" x="2067.0" y="570.0" curvePoint="false"/>
 <arcpath id="008" x="2067.0" y="554.0" curvePoint="false"/>
 <arcpath id="009" x="2067.0" y="500.0" curvePoint="false"/>
 <arcpath id="010" x="243.0" y="444.0" curvePoint="false"/>
 <arcpath id="011" x="243.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="193.0" curvePoint="false"/>
 <arcpath id="001" x="1214.0" y="224.0" curvePoint="false"/>
 <arcpath id="002" x="1727.0" y="280.0" curvePoint="false"/>
 <arcpath id="003" x="1727.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="888.0" y="940.0" curvePoint="false"/>
 <arcpath id="002" x="870.0" y="884.0" curvePoint="false"/>
 <arcpath id="003" x="870.0" y="830.0" curvePoint="false"/>
 <arcpath id="004" x="1034.0" y="774.0" curvePoint="false"/>
 <arcpath id="005" x="1034.0" y="720.0" curvePoint="false"/>
 <arcpath id="006" x="1284.0" y="664.0" curvePoint="false"/>
 <arcpath id="007" x="1284.0" y="610.0" curvePoint="false"/>
 <arcpath id="008" x="1284.0" y="562.0" curvePoint="false"/>
 <arcpath id="009" x="2047.0" y="562.0" curvePoint="false"/>
 <arcpath id="010" x="2047.0" y="554.0" curvePoint="false"/>
 <arcpath id="011" x="2047.0" y="500.0" curvePoint="false"/>
 <arcpath id="012" x="1095.0" y="444.0" curvePoint="false"/>
 <arcpath id="013" x="1095.0" y="390.0" curvePoint="false"/>
 <arcpath id="014" x="1730.0" y="334.0" curvePoint="false"/>
 <arcpath id="015" x="1727.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="246.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="1718.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="1727.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1498.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="1498.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="1736.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="1727.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1727.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1724.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="483.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="483.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1727.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1730.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1095.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1095.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="2047.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="2047.0" y="554.0" curvePoint="false"/>
 <arcpath id="006" x="2047.0" y="562.0" curvePoint="false"/>
 <arcpath id="007" x="1284.0" y="562.0" curvePoint="false"/>
 <arcpath id="008" x="1284.0" y="610.0" curvePoint="false"/>
 <arcpath id="009" x="1284.0" y="664.0" curvePoint="false"/>
 <arcpath id="010" x="1034.0" y="720.0" curvePoint="false"/>
 <arcpath id="011" x="1034.0" y="774.0" curvePoint="false"/>
 <arcpath id="012" x="870.0" y="830.0" curvePoint="false"/>
 <arcpath id="013" x="870.0" y="884.0" curvePoint="false"/>
 <arcpath id="014" x="888.0" y="940.0" curvePoint="false"/>
 <arcpath id="015" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1727.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1718.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="246.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1727.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="1736.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1498.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1498.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held to Back.DefenderTask.call.Engage" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" target="Back.DefenderTask.call.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="483.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.Engage to task.Back.Engage" source="Back.DefenderTask.call.Engage" target="task.Back.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="486.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="3833.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="3833.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.Engage to Back.Engage.begin" source="Back.DefenderTask.call.Engage" target="Back.Engage.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="480.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="3543.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="3543.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.begin to Back.Engage.start.MarkAttacker" source="Back.Engage.begin" target="Back.Engage.start.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3543.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="3543.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="3623.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="3623.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.MarkAttacker to action.Back.MarkAttacker" source="Back.Engage.start.MarkAttacker" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3623.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="3620.0" y="884.0" curvePoint="false"/>
 <arcpath id="002" x="3570.0" y="940.0" curvePoint="false"/>
 <arcpath id="003" x="3570.0" y="994.0" curvePoint="false"/>
 <arcpath id="004" x="3588.0" y="1050.0" curvePoint="false"/>
 <arcpath id="005" x="3588.0" y="1073.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.MarkAttacker to Back.Engage.MarkAttacker.running" source="Back.Engage.start.MarkAttacker" target="Back.Engage.MarkAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3623.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="3626.0" y="884.0" curvePoint="false"/>
 <arcpath id="002" x="3640.0" y="940.0" curvePoint="false"/>
 <arcpath id="003" x="3640.0" y="994.0" curvePoint="false"/>
 <arcpath id="004" x="3804.0" y="1050.0" curvePoint="false"/>
 <arcpath id="005" x="3804.0" y="1073.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3588.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="3591.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="3690.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="3693.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3804.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="3807.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="3696.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="3693.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.Engage.stop.MarkAttacker" source="Back.DefMarking" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3763.0" y="1293.0" curvePoint="false"/>
 <arcpath id="001" x="3763.0" y="1270.0" curvePoint="false"/>
 <arcpath id="002" x="3696.0" y="1214.0" curvePoint="false"/>
 <arcpath id="003" x="3693.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3693.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="3690.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="3410.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="3410.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="3460.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="3463.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.DefMarking" source="Back.Engage.stop.MarkAttacker" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3693.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="3696.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="3763.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="3763.0" y="1293.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker_2" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3588.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="3585.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="3428.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="3428.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker_2" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3804.0" y="1073.0" curvePoint="false"/>
 <arcpath id="001" x="3801.0" y="1104.0" curvePoint="false"/>
 <arcpath id="002" x="3434.0" y="1160.0" curvePoint="false"/>
 <arcpath id="003" x="3428.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.Engage.stop.MarkAttacker_2" source="NOT_BallInPenaltyArea" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1665.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="1665.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="215.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="215.0" y="554.0" curvePoint="false"/>
 <arcpath id="004" x="215.0" y="610.0" curvePoint="false"/>
 <arcpath id="005" x="215.0" y="664.0" curvePoint="false"/>
 <arcpath id="006" x="320.0" y="720.0" curvePoint="false"/>
 <arcpath id="007" x="320.0" y="774.0" curvePoint="false"/>
 <arcpath id="008" x="748.0" y="830.0" curvePoint="false"/>
 <arcpath id="009" x="748.0" y="884.0" curvePoint="false"/>
 <arcpath id="010" x="420.0" y="940.0" curvePoint="false"/>
 <arcpath id="011" x="420.0" y="994.0" curvePoint="false"/>
 <arcpath id="012" x="420.0" y="1050.0" curvePoint="false"/>
 <arcpath id="013" x="420.0" y="1104.0" curvePoint="false"/>
 <arcpath id="014" x="3422.0" y="1160.0" curvePoint="false"/>
 <arcpath id="015" x="3428.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker_2" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="3428.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="3480.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="3480.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="3466.0" y="1380.0" curvePoint="false"/>
 <arcpath id="005" x="3463.0" y="1403.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to NOT_BallInPenaltyArea" source="Back.Engage.stop.MarkAttacker_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="3422.0" y="1160.0" curvePoint="false"/>
 <arcpath id="002" x="420.0" y="1104.0" curvePoint="false"/>
 <arcpath id="003" x="420.0" y="1050.0" curvePoint="false"/>
 <arcpath id="004" x="420.0" y="994.0" curvePoint="false"/>
 <arcpath id="005" x="420.0" y="940.0" curvePoint="false"/>
 <arcpath id="006" x="748.0" y="884.0" curvePoint="false"/>
 <arcpath id="007" x="748.0" y="830.0" curvePoint="false"/>
 <arcpath id="008" x="320.0" y="774.0" curvePoint="false"/>
 <arcpath id="009" x="320.0" y="720.0" curvePoint="false"/>
 <arcpath id="010" x="215.0" y="664.0" curvePoint="false"/>
 <arcpath id="011" x="215.0" y="610.0" curvePoint="false"/>
 <arcpath id="012" x="215.0" y="554.0" curvePoint="false"/>
 <arcpath id="013" x="215.0" y="500.0" curvePoint="false"/>
 <arcpath id="014" x="1665.0" y="444.0" curvePoint="false"/>
 <arcpath id="015" x="1665.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.after.MarkAttacker to Back.Engage.start.TackleAttacker" source="Back.Engage.after.MarkAttacker" target="Back.Engage.start.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3463.0" y="1403.0" curvePoint="false"/>
 <arcpath id="001" x="3463.0" y="1434.0" curvePoint="false"/>
 <arcpath id="002" x="3463.0" y="1490.0" curvePoint="false"/>
 <arcpath id="003" x="3463.0" y="1513.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.TackleAttacker to action.Back.TackleAttacker" source="Back.Engage.start.TackleAttacker" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3463.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="3466.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="3815.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="3815.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="3833.0" y="1710.0" curvePoint="false"/>
 <arcpath id="005" x="3833.0" y="1733.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.TackleAttacker to Back.Engage.TackleAttacker.running" source="Back.Engage.start.TackleAttacker" target="Back.Engage.TackleAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3463.0" y="1513.0" curvePoint="false"/>
 <arcpath id="001" x="3460.0" y="1544.0" curvePoint="false"/>
 <arcpath id="002" x="3445.0" y="1600.0" curvePoint="false"/>
 <arcpath id="003" x="3445.0" y="1654.0" curvePoint="false"/>
 <arcpath id="004" x="3463.0" y="1710.0" curvePoint="false"/>
 <arcpath id="005" x="3463.0" y="1733.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3833.0" y="1733.0" curvePoint="false"/>
 <arcpath id="001" x="3830.0" y="1764.0" curvePoint="false"/>
 <arcpath id="002" x="3734.0" y="1820.0" curvePoint="false"/>
 <arcpath id="003" x="3728.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3463.0" y="1733.0" curvePoint="false"/>
 <arcpath id="001" x="3460.0" y="1764.0" curvePoint="false"/>
 <arcpath id="002" x="3728.0" y="1820.0" curvePoint="false"/>
 <arcpath id="003" x="3728.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.Engage.stop.TackleAttacker" source="Back.DefHasBall" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3378.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="3378.0" y="994.0" curvePoint="false"/>
 <arcpath id="002" x="3360.0" y="1050.0" curvePoint="false"/>
 <arcpath id="003" x="3360.0" y="1104.0" curvePoint="false"/>
 <arcpath id="004" x="3360.0" y="1160.0" curvePoint="false"/>
 <arcpath id="005" x="3360.0" y="1214.0" curvePoint="false"/>
 <arcpath id="006" x="3360.0" y="1270.0" curvePoint="false"/>
 <arcpath id="007" x="3360.0" y="1324.0" curvePoint="false"/>
 <arcpath id="008" x="3360.0" y="1380.0" curvePoint="false"/>
 <arcpath id="009" x="3360.0" y="1434.0" curvePoint="false"/>
 <arcpath id="010" x="3360.0" y="1490.0" curvePoint="false"/>
 <arcpath id="011" x="3360.0" y="1544.0" curvePoint="false"/>
 <arcpath id="012" x="3360.0" y="1600.0" curvePoint="false"/>
 <arcpath id="013" x="3360.0" y="1654.0" curvePoint="false"/>
 <arcpath id="014" x="3360.0" y="1710.0" curvePoint="false"/>
 <arcpath id="015" x="3360.0" y="1764.0" curvePoint="false"/>
 <arcpath id="016" x="3722.0" y="1820.0" curvePoint="false"/>
 <arcpath id="017" x="3728.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.Engage.end" source="Back.Engage.stop.TackleAttacker" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3728.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="3728.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="3760.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="3763.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.DefHasBall" source="Back.Engage.stop.TackleAttacker" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3728.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="3722.0" y="1820.0" curvePoint="false"/>
 <arcpath id="002" x="3360.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="3360.0" y="1710.0" curvePoint="false"/>
 <arcpath id="004" x="3360.0" y="1654.0" curvePoint="false"/>
 <arcpath id="005" x="3360.0" y="1600.0" curvePoint="false"/>
 <arcpath id="006" x="3360.0" y="1544.0" curvePoint="false"/>
 <arcpath id="007" x="3360.0" y="1490.0" curvePoint="false"/>
 <arcpath id="008" x="3360.0" y="1434.0" curvePoint="false"/>
 <arcpath id="009" x="3360.0" y="1380.0" curvePoint="false"/>
 <arcpath id="010" x="3360.0" y="1324.0" curvePoint="false"/>
 <arcpath id="011" x="3360.0" y="1270.0" curvePoint="false"/>
 <arcpath id="012" x="3360.0" y="1214.0" curvePoint="false"/>
 <arcpath id="013" x="3360.0" y="1160.0" curvePoint="false"/>
 <arcpath id="014" x="3360.0" y="1104.0" curvePoint="false"/>
 <arcpath id="015" x="3360.0" y="1050.0" curvePoint="false"/>
 <arcpath id="016" x="3378.0" y="994.0" curvePoint="false"/>
 <arcpath id="017" x="3378.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker_2" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3833.0" y="1733.0" curvePoint="false"/>
 <arcpath id="001" x="3836.0" y="1764.0" curvePoint="false"/>
 <arcpath id="002" x="3993.0" y="1820.0" curvePoint="false"/>
 <arcpath id="003" x="3993.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker_2" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3463.0" y="1733.0" curvePoint="false"/>
 <arcpath id="001" x="3466.0" y="1764.0" curvePoint="false"/>
 <arcpath id="002" x="3987.0" y="1820.0" curvePoint="false"/>
 <arcpath id="003" x="3993.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefMarking to Back.Engage.stop.TackleAttacker_2" source="NOT_Back.DefMarking" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3916.0" y="1293.0" curvePoint="false"/>
 <arcpath id="001" x="3916.0" y="1324.0" curvePoint="false"/>
 <arcpath id="002" x="3703.0" y="1380.0" curvePoint="false"/>
 <arcpath id="003" x="3703.0" y="1434.0" curvePoint="false"/>
 <arcpath id="004" x="3717.0" y="1490.0" curvePoint="false"/>
 <arcpath id="005" x="3717.0" y="1544.0" curvePoint="false"/>
 <arcpath id="006" x="3855.0" y="1600.0" curvePoint="false"/>
 <arcpath id="007" x="3855.0" y="1654.0" curvePoint="false"/>
 <arcpath id="008" x="4045.0" y="1710.0" curvePoint="false"/>
 <arcpath id="009" x="4045.0" y="1764.0" curvePoint="false"/>
 <arcpath id="010" x="3999.0" y="1820.0" curvePoint="false"/>
 <arcpath id="011" x="3993.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to Back.Engage.end" source="Back.Engage.stop.TackleAttacker_2" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3993.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="3993.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="3766.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="3763.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to NOT_Back.DefMarking" source="Back.Engage.stop.TackleAttacker_2" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3993.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="3999.0" y="1820.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="4045.0" y="1710.0" curvePoint="false"/>
 <arcpath id="004" x="3855.0" y="1654.0" curvePoint="false"/>
 <arcpath id="005" x="3855.0" y="1600.0" curvePoint="false"/>
 <arcpath id="006" x="3717.0" y="1544.0" curvePoint="false"/>
 <arcpath id="007" x="3717.0" y="1490.0" curvePoint="false"/>
 <arcpath id="008" x="3703.0" y="1434.0" curvePoint="false"/>
 <arcpath id="009" x="3703.0" y="1380.0" curvePoint="false"/>
 <arcpath id="010" x="3916.0" y="1324.0" curvePoint="false"/>
 <arcpath id="011" x="3916.0" y="1293.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.end to Back.Engage.finish" source="Back.Engage.end" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3763.0" y="1953.0" curvePoint="false"/>
 <arcpath id="001" x="3763.0" y="1984.0" curvePoint="false"/>
 <arcpath id="002" x="3908.0" y="2040.0" curvePoint="false"/>
 <arcpath id="003" x="3908.0" y="2063.0" curvePoint="false"/>
</arc>
<arc id="task.Back.Engage to Back.Engage.finish" source="task.Back.Engage" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3833.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="3833.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="3863.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="3863.0" y="884.0" curvePoint="false"/>
 <arcpath id="004" x="3815.0" y="940.0" curvePoint="false"/>
 <arcpath id="005" x="3815.0" y="994.0" curvePoint="false"/>
 <arcpath id="006" x="4058.0" y="1050.0" curvePoint="false"/>
 <arcpath id="007" x="4058.0" y="1104.0" curvePoint="false"/>
 <arcpath id="008" x="3926.0" y="1160.0" curvePoint="false"/>
 <arcpath id="009" x="3926.0" y="1214.0" curvePoint="false"/>
 <arcpath id="010" x="3675.0" y="1270.0" curvePoint="false"/>
 <arcpath id="011" x="3675.0" y="1324.0" curvePoint="false"/>
 <arcpath id="012" x="3713.0" y="1380.0" curvePoint="false"/>
 <arcpath id="013" x="3713.0" y="1434.0" curvePoint="false"/>
 <arcpath id="014" x="3975.0" y="1490.0" curvePoint="false"/>
 <arcpath id="015" x="3975.0" y="1544.0" curvePoint="false"/>
 <arcpath id="016" x="3925.0" y="1600.0" curvePoint="false"/>
 <arcpath id="017" x="3925.0" y="1654.0" curvePoint="false"/>
 <arcpath id="018" x="4055.0" y="1710.0" curvePoint="false"/>
 <arcpath id="019" x="4055.0" y="1764.0" curvePoint="false"/>
 <arcpath id="020" x="4254.0" y="1820.0" curvePoint="false"/>
 <arcpath id="021" x="4254.0" y="1874.0" curvePoint="false"/>
 <arcpath id="022" x="3925.0" y="1930.0" curvePoint="false"/>
 <arcpath id="023" x="3925.0" y="1984.0" curvePoint="false"/>
 <arcpath id="024" x="3914.0" y="2040.0" curvePoint="false"/>
 <arcpath id="025" x="3908.0" y="2063.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.finish to Back.DefenderTask.begin" source="Back.Engage.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3908.0" y="2063.0" curvePoint="false"/>
 <arcpath id="001" x="3902.0" y="2040.0" curvePoint="false"/>
 <arcpath id="002" x="2588.0" y="1984.0" curvePoint="false"/>
 <arcpath id="003" x="2588.0" y="1930.0" curvePoint="false"/>
 <arcpath id="004" x="2588.0" y="1874.0" curvePoint="false"/>
 <arcpath id="005" x="2588.0" y="1820.0" curvePoint="false"/>
 <arcpath id="006" x="2588.0" y="1764.0" curvePoint="false"/>
 <arcpath id="007" x="2588.0" y="1710.0" curvePoint="false"/>
 <arcpath id="008" x="2588.0" y="1654.0" curvePoint="false"/>
 <arcpath id="009" x="2588.0" y="1600.0" curvePoint="false"/>
 <arcpath id="010" x="2588.0" y="1544.0" curvePoint="false"/>
 <arcpath id="011" x="2588.0" y="1490.0" curvePoint="false"/>
 <arcpath id="012" x="2588.0" y="1434.0" curvePoint="false"/>
 <arcpath id="013" x="2588.0" y="1380.0" curvePoint="false"/>
 <arcpath id="014" x="2588.0" y="1324.0" curvePoint="false"/>
 <arcpath id="015" x="2588.0" y="1270.0" curvePoint="false"/>
 <arcpath id="016" x="2588.0" y="1214.0" curvePoint="false"/>
 <arcpath id="017" x="2588.0" y="1160.0" curvePoint="false"/>
 <arcpath id="018" x="2588.0" y="1104.0" curvePoint="false"/>
 <arcpath id="019" x="2588.0" y="1050.0" curvePoint="false"/>
 <arcpath id="020" x="2588.0" y="994.0" curvePoint="false"/>
 <arcpath id="021" x="2588.0" y="940.0" curvePoint="false"/>
 <arcpath id="022" x="2588.0" y="884.0" curvePoint="false"/>
 <arcpath id="023" x="2588.0" y="830.0" curvePoint="false"/>
 <arcpath id="024" x="2588.0" y="774.0" curvePoint="false"/>
 <arcpath id="025" x="2588.0" y="720.0" curvePoint="false"/>
 <arcpath id="026" x="2588.0" y="664.0" curvePoint="false"/>
 <arcpath id="027" x="2588.0" y="610.0" curvePoint="false"/>
 <arcpath id="028" x="2588.0" y="554.0" curvePoint="false"/>
 <arcpath id="029" x="2588.0" y="500.0" curvePoint="false"/>
 <arcpath id="030" x="2588.0" y="444.0" curvePoint="false"/>
 <arcpath id="031" x="2588.0" y="390.0" curvePoint="false"/>
 <arcpath id="032" x="2588.0" y="334.0" curvePoint="false"/>
 <arcpath id="033" x="2588.0" y="280.0" curvePoint="false"/>
 <arcpath id="034" x="2588.0" y="244.0" curvePoint="false"/>
 <arcpath id="035" x="1227.3333333333333" y="244.0" curvePoint="false"/>
 <arcpath id="036" x="1227.3333333333333" y="224.0" curvePoint="false"/>
 <arcpath id="037" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="193.0" curvePoint="false"/>
 <arcpath id="001" x="1208.6666666666667" y="224.0" curvePoint="false"/>
 <arcpath id="002" x="693.0" y="280.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="888.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="882.0" y="940.0" curvePoint="false"/>
 <arcpath id="002" x="825.0" y="884.0" curvePoint="false"/>
 <arcpath id="003" x="825.0" y="830.0" curvePoint="false"/>
 <arcpath id="004" x="1024.0" y="774.0" curvePoint="false"/>
 <arcpath id="005" x="1024.0" y="720.0" curvePoint="false"/>
 <arcpath id="006" x="1274.0" y="664.0" curvePoint="false"/>
 <arcpath id="007" x="1274.0" y="610.0" curvePoint="false"/>
 <arcpath id="008" x="1274.0" y="558.0" curvePoint="false"/>
 <arcpath id="009" x="2037.0" y="558.0" curvePoint="false"/>
 <arcpath id="010" x="2037.0" y="554.0" curvePoint="false"/>
 <arcpath id="011" x="2037.0" y="500.0" curvePoint="false"/>
 <arcpath id="012" x="1025.0" y="444.0" curvePoint="false"/>
 <arcpath id="013" x="1025.0" y="390.0" curvePoint="false"/>
 <arcpath id="014" x="696.0" y="334.0" curvePoint="false"/>
 <arcpath id="015" x="693.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="240.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="684.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1665.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="1665.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="702.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="693.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="690.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="505.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="505.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="1098.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="1098.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="696.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1025.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1025.0" y="444.0" curvePoint="false"/>
 <arcpath id="004" x="2037.0" y="500.0" curvePoint="false"/>
 <arcpath id="005" x="2037.0" y="554.0" curvePoint="false"/>
 <arcpath id="006" x="2037.0" y="558.0" curvePoint="false"/>
 <arcpath id="007" x="1274.0" y="558.0" curvePoint="false"/>
 <arcpath id="008" x="1274.0" y="610.0" curvePoint="false"/>
 <arcpath id="009" x="1274.0" y="664.0" curvePoint="false"/>
 <arcpath id="010" x="1024.0" y="720.0" curvePoint="false"/>
 <arcpath id="011" x="1024.0" y="774.0" curvePoint="false"/>
 <arcpath id="012" x="825.0" y="830.0" curvePoint="false"/>
 <arcpath id="013" x="825.0" y="884.0" curvePoint="false"/>
 <arcpath id="014" x="882.0" y="940.0" curvePoint="false"/>
 <arcpath id="015" x="888.0" y="963.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="684.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="240.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="693.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="702.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="1665.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="1665.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held to Back.DefenderTask.start.HoldZone" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" target="Back.DefenderTask.start.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1098.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="1098.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="734.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="734.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.HoldZone to action.Back.HoldZone" source="Back.DefenderTask.start.HoldZone" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="734.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="737.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="854.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="854.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.HoldZone to Back.DefenderTask.HoldZone.running" source="Back.DefenderTask.start.HoldZone" target="Back.DefenderTask.HoldZone.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="734.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="731.0" y="664.0" curvePoint="false"/>
 <arcpath id="002" x="568.0" y="720.0" curvePoint="false"/>
 <arcpath id="003" x="568.0" y="743.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="854.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="860.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1926.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1929.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="568.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="574.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="1920.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="1929.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.stop.HoldZone" source="BallInPenaltyArea" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1498.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="1498.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="2538.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="2538.0" y="554.0" curvePoint="false"/>
 <arcpath id="004" x="1610.0" y="610.0" curvePoint="false"/>
 <arcpath id="005" x="1610.0" y="664.0" curvePoint="false"/>
 <arcpath id="006" x="1757.0" y="720.0" curvePoint="false"/>
 <arcpath id="007" x="1757.0" y="774.0" curvePoint="false"/>
 <arcpath id="008" x="1932.0" y="830.0" curvePoint="false"/>
 <arcpath id="009" x="1929.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1929.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1938.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="2558.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="2558.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="2558.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="2558.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="2558.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="2558.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="2558.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="2558.0" y="390.0" curvePoint="false"/>
 <arcpath id="010" x="2558.0" y="334.0" curvePoint="false"/>
 <arcpath id="011" x="2558.0" y="280.0" curvePoint="false"/>
 <arcpath id="012" x="2558.0" y="232.0" curvePoint="false"/>
 <arcpath id="013" x="1219.3333333333333" y="232.0" curvePoint="false"/>
 <arcpath id="014" x="1219.3333333333333" y="224.0" curvePoint="false"/>
 <arcpath id="015" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone to BallInPenaltyArea" source="Back.DefenderTask.stop.HoldZone" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1929.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="1932.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="1757.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="1757.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="1610.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="1610.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="2538.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="2538.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="1498.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="1498.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_2" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="854.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="848.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="201.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="198.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_2" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="568.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="562.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="195.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="198.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.stop.HoldZone_2" source="Keeper.GKHasBall" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="554.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="610.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="664.0" curvePoint="false"/>
 <arcpath id="006" x="300.0" y="720.0" curvePoint="false"/>
 <arcpath id="007" x="300.0" y="774.0" curvePoint="false"/>
 <arcpath id="008" x="189.0" y="830.0" curvePoint="false"/>
 <arcpath id="009" x="198.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_2" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="198.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="207.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="2568.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="2568.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="2568.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="2568.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="2568.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="2568.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="2568.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="2568.0" y="390.0" curvePoint="false"/>
 <arcpath id="010" x="2568.0" y="334.0" curvePoint="false"/>
 <arcpath id="011" x="2568.0" y="280.0" curvePoint="false"/>
 <arcpath id="012" x="2568.0" y="236.0" curvePoint="false"/>
 <arcpath id="013" x="1222.0" y="236.0" curvePoint="false"/>
 <arcpath id="014" x="1222.0" y="224.0" curvePoint="false"/>
 <arcpath id="015" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Keeper.GKHasBall" source="Back.DefenderTask.stop.HoldZone_2" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="198.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="189.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="300.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="300.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="83.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="83.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_3" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="854.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="854.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="477.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="477.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_3" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="568.0" y="743.0" curvePoint="false"/>
 <arcpath id="001" x="568.0" y="774.0" curvePoint="false"/>
 <arcpath id="002" x="471.0" y="830.0" curvePoint="false"/>
 <arcpath id="003" x="477.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderTask.stop.HoldZone_3" source="Back.DefHasBall" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3378.0" y="963.0" curvePoint="false"/>
 <arcpath id="001" x="3375.0" y="940.0" curvePoint="false"/>
 <arcpath id="002" x="477.0" y="884.0" curvePoint="false"/>
 <arcpath id="003" x="477.0" y="853.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="477.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="830.0" curvePoint="false"/>
 <arcpath id="002" x="2578.0" y="774.0" curvePoint="false"/>
 <arcpath id="003" x="2578.0" y="720.0" curvePoint="false"/>
 <arcpath id="004" x="2578.0" y="664.0" curvePoint="false"/>
 <arcpath id="005" x="2578.0" y="610.0" curvePoint="false"/>
 <arcpath id="006" x="2578.0" y="554.0" curvePoint="false"/>
 <arcpath id="007" x="2578.0" y="500.0" curvePoint="false"/>
 <arcpath id="008" x="2578.0" y="444.0" curvePoint="false"/>
 <arcpath id="009" x="2578.0" y="390.0" curvePoint="false"/>
 <arcpath id="010" x="2578.0" y="334.0" curvePoint="false"/>
 <arcpath id="011" x="2578.0" y="280.0" curvePoint="false"/>
 <arcpath id="012" x="2578.0" y="240.0" curvePoint="false"/>
 <arcpath id="013" x="1224.6666666666667" y="240.0" curvePoint="false"/>
 <arcpath id="014" x="1224.6666666666667" y="224.0" curvePoint="false"/>
 <arcpath id="015" x="1218.0" y="193.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefHasBall" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="477.0" y="853.0" curvePoint="false"/>
 <arcpath id="001" x="477.0" y="884.0" curvePoint="false"/>
 <arcpath id="002" x="3375.0" y="940.0" curvePoint="false"/>
 <arcpath id="003" x="3378.0" y="963.0" curvePoint="false"/>
</arc>
</net>
</pnml>
