<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.BallInterception">
 <graphics><position x="948.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="1143.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="508.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="1268.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="1008.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="828.0" y="390.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1040.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="1992.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="1326.0" y="830.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="1143.0" y="830.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="948.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="1008.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="468.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="880.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="840.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="547.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="748.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="1460.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="1295.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="1218.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="988.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="1573.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="1628.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="1371.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1368.0" y="2150.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1479.0" y="2150.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="789.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="1076.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="268.0" y="830.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1207.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="468.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="768.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="941.0" y="830.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="603.0" y="830.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="568.0" y="1050.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="188.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="1512.0" y="390.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1808.0" y="280.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="1568.0" y="830.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="1783.0" y="610.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="1448.0" y="610.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="1752.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="1184.0" y="390.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="868.0" y="280.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="1132.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="1106.0" y="610.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="1851.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="1007.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="1121.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="1682.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="1437.0" y="720.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="805.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="468.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="830.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="1411.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="1122.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="1132.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="1048.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="1693.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="1368.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="1546.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="808.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="1108.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="448.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="988.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="768.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="782.0" y="720.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="516.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="468.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="468.0" y="720.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="488.0" y="940.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="747.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="188.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="1768.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="1361.0" y="500.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1123.0" y="720.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="1658.0" y="940.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="1788.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="1267.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="828.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="1033.0" y="500.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="1070.0" y="940.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="1348.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="1611.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="1268.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="428.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="508.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1158.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1155.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1136.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1136.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1055.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1055.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1119.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="1119.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="1282.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="1282.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="1109.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="1109.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="1109.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="1109.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="1398.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="1398.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="1313.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="1313.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="1699.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="1699.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2296.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2296.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="1944.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="1944.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="1851.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="1851.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="1245.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="1245.0" y="272.0" curvePoint="false"/>
 <arcpath id="026" x="1139.0" y="216.0" curvePoint="false"/>
 <arcpath id="027" x="1136.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1136.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1133.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="825.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="825.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="843.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="843.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1136.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1139.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1245.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1245.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1851.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1851.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1944.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1944.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="2296.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="2296.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1699.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1699.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1313.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1313.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1398.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1398.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="1109.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="1109.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1109.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1109.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="1282.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="1282.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="1119.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="1119.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="1055.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="1055.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="849.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1697.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1697.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1697.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1697.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2007.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2007.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2007.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2007.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1452.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1452.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1452.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1455.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1341.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1341.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1452.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1449.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1158.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1158.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1158.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1152.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="820.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="820.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="895.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="895.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="1550.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="1550.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="1335.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="1335.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="1119.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="1119.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="823.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="820.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="820.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="817.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="483.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="483.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="820.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="823.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1119.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1119.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="1335.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="1335.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="1550.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="1550.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="1345.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="1345.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="895.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="895.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="483.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="486.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="855.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="480.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="562.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="562.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="855.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="848.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="562.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="562.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="842.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="763.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="757.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="848.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="845.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="842.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="665.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="665.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="665.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="1035.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1035.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="1020.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="1023.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="845.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="848.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="757.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="763.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1158.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1158.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1426.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1426.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="763.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="769.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1109.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="1109.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="1063.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="1063.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="1089.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="1089.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="1089.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="1089.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="707.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="707.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="1423.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="1426.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1426.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1429.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1165.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1475.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1475.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1426.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="707.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="707.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1089.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1089.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="1089.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="1089.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="1063.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="1063.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="1109.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="1109.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="769.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="763.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1475.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1472.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1137.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1137.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1137.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1137.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1310.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1310.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1310.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1310.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1147.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1147.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1147.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1150.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1409.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1409.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1233.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1233.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1147.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1144.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1399.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1399.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1003.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1003.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1233.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1233.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1069.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1003.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1003.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1063.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="895.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="895.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1057.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="1063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1063.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1026.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1057.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="895.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="895.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1475.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1478.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1708.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1708.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1708.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1708.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1588.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1588.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1588.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1383.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1383.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1386.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1439.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1439.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1640.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1643.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1380.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1419.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1419.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1386.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1386.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1646.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1564.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1561.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1386.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1389.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1558.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1561.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1389.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1445.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1445.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1445.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1445.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="1564.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="1561.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1561.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1558.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1032.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1561.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1564.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1445.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1445.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1445.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1445.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1389.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1383.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1634.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="829.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1386.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1383.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="823.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="895.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="889.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="817.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="823.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="823.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1014.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="817.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="889.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="895.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1026.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1123.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1123.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1377.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1126.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1123.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1123.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1120.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="963.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="963.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1123.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1126.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1377.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1383.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1020.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="460.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="463.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1494.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1494.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="463.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="463.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="463.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="466.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="2217.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="2217.0" y="1922.0" curvePoint="false"/>
 <arcpath id="004" x="2217.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="2217.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="2217.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="2217.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="2217.0" y="1646.0" curvePoint="false"/>
 <arcpath id="009" x="2217.0" y="1592.0" curvePoint="false"/>
 <arcpath id="010" x="2217.0" y="1536.0" curvePoint="false"/>
 <arcpath id="011" x="2217.0" y="1482.0" curvePoint="false"/>
 <arcpath id="012" x="2217.0" y="1426.0" curvePoint="false"/>
 <arcpath id="013" x="2217.0" y="1372.0" curvePoint="false"/>
 <arcpath id="014" x="2217.0" y="1316.0" curvePoint="false"/>
 <arcpath id="015" x="2217.0" y="1262.0" curvePoint="false"/>
 <arcpath id="016" x="2217.0" y="1206.0" curvePoint="false"/>
 <arcpath id="017" x="2217.0" y="1152.0" curvePoint="false"/>
 <arcpath id="018" x="2217.0" y="1096.0" curvePoint="false"/>
 <arcpath id="019" x="2217.0" y="1042.0" curvePoint="false"/>
 <arcpath id="020" x="2217.0" y="986.0" curvePoint="false"/>
 <arcpath id="021" x="2217.0" y="932.0" curvePoint="false"/>
 <arcpath id="022" x="1164.0" y="876.0" curvePoint="false"/>
 <arcpath id="023" x="1158.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="463.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="463.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1494.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1494.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="963.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="963.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1000.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1003.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1341.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1341.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1645.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1645.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="1305.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="1305.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="1729.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="1729.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="1680.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="1680.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="1560.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="1560.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="1355.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="1355.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="1429.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="1429.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="1605.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="1605.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="1254.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="1254.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="1151.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="1151.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="925.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="925.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="985.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="985.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="1084.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="1084.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="1006.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="1003.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1003.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1003.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1020.6" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="843.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="783.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="783.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="783.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="783.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="804.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="804.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="804.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="804.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="797.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="797.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="797.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="800.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1303.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1303.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="1388.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="1388.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="1099.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="1099.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="1099.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="1099.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="1091.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="1091.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="797.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="794.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="283.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="283.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1091.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1091.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="534.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="531.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="283.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="285.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="285.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="285.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="285.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="285.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="534.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="534.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="528.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="531.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1222.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1225.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="534.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="531.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="531.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="528.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="485.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="485.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="485.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="485.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="485.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="485.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="643.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="643.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="525.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="525.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="525.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="525.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="525.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="525.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1015.8" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="531.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="534.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1225.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1222.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="837.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="483.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="483.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="483.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="486.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="953.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="956.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="483.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="480.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="618.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="618.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="956.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="953.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="506.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="503.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="618.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="618.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="500.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="503.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="583.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="506.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="503.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="503.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="500.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="525.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="525.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="783.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="783.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="503.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="506.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="583.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="783.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="783.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="762.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="762.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="762.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="765.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1085.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1091.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="762.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="759.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="203.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1091.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1085.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="206.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="203.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="200.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1222.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1219.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="206.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="200.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="245.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="245.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="245.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="245.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="633.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="633.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="485.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="485.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="485.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="485.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="485.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="485.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1011.0" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="206.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1219.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1222.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1158.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1161.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1783.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1783.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1823.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1786.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1783.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1783.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1780.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1181.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1181.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1527.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1527.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1783.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1786.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1823.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1527.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1527.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1376.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1376.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1376.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1379.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1798.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1798.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1376.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1373.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1463.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1798.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1798.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1141.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1138.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1463.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1135.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1138.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="763.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="763.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1099.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="1099.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="1053.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="1053.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="1079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="1079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="1079.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="1079.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="697.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="697.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="792.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="792.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="928.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="928.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="1135.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="1138.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1138.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1141.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1583.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1138.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1135.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="928.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="928.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="792.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="792.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="697.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="697.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="1079.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="1079.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="1079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="1079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="1053.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="1053.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="1099.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="1099.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="763.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="763.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1583.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1673.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1673.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1673.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1670.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1739.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1739.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="1906.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="1906.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="1828.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="1828.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="1588.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="1588.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="1449.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="1449.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="1646.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="1643.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1673.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1676.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1585.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1585.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1767.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1767.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1652.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1800.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1803.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1767.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1770.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1936.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1936.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="2207.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="2207.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="1936.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="1936.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="1785.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="1785.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="1805.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="1805.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="1806.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="1803.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1383.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1345.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1345.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="1806.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="1803.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1800.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1305.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1305.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1305.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1305.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1035.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1806.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1345.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1345.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1383.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1383.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1640.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1282.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1282.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1767.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1764.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1916.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1916.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1838.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1838.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="1598.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="1598.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="1459.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="1459.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="1785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="1785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="1288.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="1282.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="895.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="901.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1615.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1615.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1276.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="1282.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1282.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1282.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1165.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="965.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="965.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1025.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1025.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1094.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1094.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1025.4" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1282.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1276.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1615.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1615.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="901.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="895.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1158.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1149.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="843.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="843.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="883.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="883.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="840.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="843.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="846.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1171.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1171.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1199.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1199.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="843.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="840.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="883.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="883.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1199.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1199.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1048.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1048.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1048.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1045.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1093.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1093.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="1100.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="1100.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="959.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="956.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1048.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1051.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1121.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1121.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="956.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="959.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1082.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1085.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1121.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1121.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1110.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1110.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="1293.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="1293.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="1088.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="1085.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="583.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="586.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="1082.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="1085.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1085.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1088.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1147.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1147.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1085.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1082.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="586.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="583.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1147.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1147.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1363.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1363.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1360.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1097.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1091.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1366.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1866.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1866.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1091.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1097.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1626.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1866.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1866.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1626.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1626.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1022.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1022.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1861.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1861.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1954.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1954.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2306.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2306.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1765.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1765.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1886.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1886.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1927.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1927.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="2035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="2035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="1926.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="1926.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="2197.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="2197.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="1632.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="1626.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1626.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1795.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1795.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="1759.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1759.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="1265.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="1265.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="1286.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="1286.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="1265.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="1265.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="1265.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="1265.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="1265.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="1265.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1030.2" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1023.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1626.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1632.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="2197.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="2197.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="1926.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="1926.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="2035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="2035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="1765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="1765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="1927.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="1927.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="1886.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="1886.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="1765.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="1765.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="2306.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="2306.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="1954.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="1954.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="1861.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="1861.0" y="382.0" curvePoint="false"/>
 <arcpath id="022" x="1022.0" y="326.0" curvePoint="false"/>
 <arcpath id="023" x="1022.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1026.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1280.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1283.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1383.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1383.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="1365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="1365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="1365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="1365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="1286.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="1283.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1283.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1283.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1283.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1283.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1283.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1286.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="1365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="1365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1383.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1383.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1020.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="443.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="443.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1494.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1494.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="437.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="443.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="443.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="449.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2316.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2316.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2316.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2316.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2316.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2316.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2316.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2316.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="2316.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="2316.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="2316.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="2316.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="2316.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="2316.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="2316.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="2316.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="2316.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="2316.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="2316.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="2316.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="2316.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="2316.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="2316.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="2316.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="2316.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="2316.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="2316.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="2316.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="2316.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="2316.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="2316.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="2316.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="2316.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="2316.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="2316.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="2316.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="2316.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="2316.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="2316.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="2316.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="2316.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="2316.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="2316.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="2316.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="1167.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="1158.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="443.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="437.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1494.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1494.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1283.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1283.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="526.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="523.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="963.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="963.0" y="106.0" curvePoint="false"/>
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
 <arcpath id="026" x="65.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="65.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="65.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="65.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="65.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="65.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="65.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="65.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="65.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="65.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="65.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="65.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="65.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="65.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="65.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="65.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="65.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="65.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="65.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="520.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="523.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="523.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="523.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="523.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="523.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
