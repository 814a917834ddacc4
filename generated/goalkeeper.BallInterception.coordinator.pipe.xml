<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.BallInterception">
 <graphics><position x="1008.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="1203.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="448.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="1448.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="1113.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="798.0" y="390.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="938.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="1926.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="3368.0" y="830.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="2768.0" y="830.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="2918.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="2993.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="2378.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="2760.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="2636.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="2343.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2628.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="3213.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="2918.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="3188.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="2958.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="3288.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="3598.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="3341.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="3413.0" y="2150.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="3524.0" y="2150.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="723.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="618.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="208.0" y="830.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1105.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="378.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="483.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="881.0" y="830.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="543.0" y="830.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="523.0" y="1050.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="128.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="1482.0" y="390.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1883.0" y="280.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="1673.0" y="830.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="1717.0" y="610.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="1382.0" y="610.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="1708.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="1154.0" y="390.0"/></graphics>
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
 <graphics><position x="1253.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="1040.0" y="610.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="1528.0" y="1380.0"/></graphics>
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
 <graphics><position x="1288.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="1637.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="1378.0" y="720.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="2628.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="2378.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="2548.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="3068.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="2848.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="2918.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="2973.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="3368.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="3288.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="3288.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="2733.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="3138.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="2343.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="2958.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="723.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="723.0" y="720.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="456.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="378.0" y="500.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="378.0" y="720.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="413.0" y="940.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="483.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="128.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="1813.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="1316.0" y="500.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1064.0" y="720.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="1673.0" y="940.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="1848.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="1218.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="798.0" y="170.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="988.0" y="500.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="903.0" y="940.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="1328.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="1598.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="1448.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="338.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="448.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1215.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1303.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1303.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="953.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="953.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="935.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="935.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="935.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="935.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="835.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="835.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="814.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="814.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="720.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="720.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="1231.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="1231.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="1180.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="1180.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="1640.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="1640.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2230.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2230.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="1899.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="1899.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="1821.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="1821.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="1410.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="1410.0" y="272.0" curvePoint="false"/>
 <arcpath id="026" x="1306.0" y="216.0" curvePoint="false"/>
 <arcpath id="027" x="1303.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1303.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1300.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="795.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="795.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="813.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="813.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1303.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1306.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1410.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1410.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1821.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1821.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1899.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1899.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="2230.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="2230.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1640.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1640.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1180.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1180.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1231.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1231.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="720.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="720.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="814.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="814.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="835.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="835.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="935.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="935.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="935.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="935.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="953.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="953.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="813.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="819.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1652.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1652.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1652.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1652.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1941.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1941.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1941.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1941.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1393.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1393.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1393.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1396.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="3383.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="3383.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1393.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1390.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="2783.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="2783.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2783.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2777.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2643.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2643.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2775.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2775.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3131.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3131.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3173.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3173.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3061.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3061.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="2915.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="2915.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="2915.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="2915.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="2646.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="2643.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2640.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2375.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2375.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2393.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2393.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2646.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2915.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2915.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2915.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2915.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="3061.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="3061.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="3173.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="3173.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="3131.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="3131.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="2775.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="2775.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2393.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2393.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="2393.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="2393.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2393.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2396.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2651.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2651.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2393.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2390.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2358.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2358.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2651.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2651.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2566.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2358.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2358.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2560.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2643.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2566.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="2563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2560.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2545.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2545.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="2545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="2545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="2960.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="2960.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="3005.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="3008.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2566.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2643.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2643.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2783.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2783.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="3083.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="3083.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2649.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2817.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="2817.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="2849.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="2849.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="2654.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="2654.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="2675.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="2675.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="2580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="2580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3080.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3083.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3083.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="3086.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="3210.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="3210.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="3228.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="3228.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3083.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="3080.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2675.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2675.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="2654.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="2654.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="2849.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="2849.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="2817.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="2817.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="2649.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="2643.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3228.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="3225.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="2863.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2863.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2933.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2933.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2933.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2933.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2933.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2933.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2933.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2936.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3030.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3030.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="3203.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="3203.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2933.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2930.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2917.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2917.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="2973.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="2973.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3203.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3203.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2994.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2988.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2973.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2973.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2988.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2988.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2775.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2775.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2695.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2695.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2982.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="2988.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2988.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2988.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="3011.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3008.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2988.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2982.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2695.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2695.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2775.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2775.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3228.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="3231.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3383.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3383.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3383.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="3303.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="3303.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3303.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="3303.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="3303.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="3303.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3303.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="3306.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3285.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3285.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="3616.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="3613.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3303.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="3300.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3100.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3100.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="3356.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="3356.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3613.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3622.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3306.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3303.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3356.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3359.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3300.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3303.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3434.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="3460.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="3460.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="3460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="3460.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="3306.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="3303.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3303.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="3300.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="3017.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3008.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3303.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="3306.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="3460.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="3460.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="3460.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="3434.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="3428.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3613.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3616.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2754.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2748.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3356.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3353.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2748.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2748.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2775.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2769.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2742.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="2748.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2748.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2748.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2999.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3008.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2748.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2742.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2769.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2775.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3008.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="3011.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3153.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3153.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3428.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="3156.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="3153.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3153.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3150.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="2915.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="2915.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="2933.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="2933.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3153.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3156.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3428.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3428.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3008.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="3005.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2355.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2358.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3539.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3539.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="2358.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="2358.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2358.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2361.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="3755.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="3755.0" y="1922.0" curvePoint="false"/>
 <arcpath id="004" x="3755.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="3755.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="3755.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="3755.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="3755.0" y="1646.0" curvePoint="false"/>
 <arcpath id="009" x="3755.0" y="1592.0" curvePoint="false"/>
 <arcpath id="010" x="3755.0" y="1536.0" curvePoint="false"/>
 <arcpath id="011" x="3755.0" y="1482.0" curvePoint="false"/>
 <arcpath id="012" x="3755.0" y="1426.0" curvePoint="false"/>
 <arcpath id="013" x="3755.0" y="1372.0" curvePoint="false"/>
 <arcpath id="014" x="3755.0" y="1316.0" curvePoint="false"/>
 <arcpath id="015" x="3755.0" y="1262.0" curvePoint="false"/>
 <arcpath id="016" x="3755.0" y="1206.0" curvePoint="false"/>
 <arcpath id="017" x="3755.0" y="1152.0" curvePoint="false"/>
 <arcpath id="018" x="3755.0" y="1096.0" curvePoint="false"/>
 <arcpath id="019" x="3755.0" y="1042.0" curvePoint="false"/>
 <arcpath id="020" x="3755.0" y="986.0" curvePoint="false"/>
 <arcpath id="021" x="3755.0" y="932.0" curvePoint="false"/>
 <arcpath id="022" x="2789.0" y="876.0" curvePoint="false"/>
 <arcpath id="023" x="2783.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2358.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2358.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3539.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3539.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2933.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="2933.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2970.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2973.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3383.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="3383.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="3365.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="3365.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="3365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="3365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="3482.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="3482.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="3285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="3285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="3210.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="3210.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="3210.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="3210.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="3210.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="3210.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="3575.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="3575.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="3179.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="3179.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="3170.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="3170.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="2880.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="2880.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="2955.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="2955.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="3054.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="3054.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="2976.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="2973.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2973.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2973.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1140.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="813.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="813.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="738.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="738.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="738.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="738.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="741.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1110.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1110.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="1221.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="1221.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="662.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="662.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="804.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="804.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="633.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="633.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="738.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="735.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="223.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="223.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="633.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="474.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="223.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="223.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="240.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="240.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="240.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="240.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="240.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="240.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="240.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="240.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="474.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="474.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="468.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="471.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1120.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1123.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="474.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="468.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="410.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="410.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="410.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="410.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="410.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="410.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="410.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="410.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="480.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="480.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="480.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="480.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="480.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="480.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="480.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="480.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1120.8" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="474.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1123.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1120.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="813.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="807.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="393.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="393.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="393.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="393.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="393.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="393.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="393.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="393.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="393.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="393.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="393.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="396.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="893.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="896.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="393.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="390.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="558.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="558.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="896.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="893.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="431.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="428.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="558.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="558.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="425.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="428.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="538.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="535.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="431.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="428.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="428.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="425.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="480.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="480.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="498.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="498.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="428.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="431.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="538.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="498.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="498.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="498.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="498.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="498.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="501.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="627.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="633.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="498.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="495.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="143.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="143.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="627.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="146.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="143.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="143.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="143.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="140.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="143.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1120.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1117.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="146.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="143.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="143.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="140.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="170.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="170.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="170.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="170.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="170.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="170.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="170.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="170.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="410.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="410.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="410.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="410.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="410.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="410.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="410.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="410.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1116.0" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="143.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="146.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1117.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1120.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1221.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1828.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1828.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1898.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1831.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1828.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1828.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1825.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1181.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1181.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1497.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1497.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1828.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1831.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1898.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1898.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1497.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1497.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1331.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1331.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1331.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1334.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1732.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1732.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1331.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1328.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1397.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1397.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1732.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1732.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1082.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1079.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1397.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1397.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1076.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1079.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2637.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="767.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="767.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="520.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="520.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="815.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="815.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="794.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="794.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="652.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="652.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="717.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="717.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="868.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="868.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="1076.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="1079.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1079.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1082.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1688.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1688.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1079.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1076.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="868.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="868.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="717.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="717.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="652.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="652.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="794.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="794.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="815.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="815.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="520.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="520.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="767.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="767.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="2637.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="2643.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1688.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1688.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1688.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1688.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1688.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1685.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1595.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1595.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1595.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1595.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="1660.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="1660.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="1445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="1445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="1445.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="1445.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="1445.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="1445.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="3610.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="3613.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1688.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1691.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1705.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1705.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1723.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1723.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3613.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3610.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1866.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1723.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1726.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1845.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1845.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1884.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1884.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="1923.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="1923.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="1845.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="1845.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="1845.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="1845.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="1860.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="1863.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3422.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1525.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1525.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1525.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1525.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="1866.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="1863.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1860.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1485.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1485.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1485.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1485.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1485.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1485.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1135.2" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1866.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1525.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1525.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1525.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1525.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="3422.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="3428.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3613.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3604.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3604.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="1239.0" y="1764.0" curvePoint="false"/>
 <arcpath id="004" x="1239.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="1233.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1723.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1720.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1670.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1670.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1485.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1485.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="1485.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="1485.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="1485.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="1485.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="1227.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="1233.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2775.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2781.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3585.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3585.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="3585.0" y="1760.0" curvePoint="false"/>
 <arcpath id="005" x="1233.0" y="1760.0" curvePoint="false"/>
 <arcpath id="006" x="1233.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1233.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1233.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1233.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1360.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1360.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1040.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1040.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1125.6" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1233.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1233.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1233.0" y="1760.0" curvePoint="false"/>
 <arcpath id="003" x="3585.0" y="1760.0" curvePoint="false"/>
 <arcpath id="004" x="3585.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3585.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="2781.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2775.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1218.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1209.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="813.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="813.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="883.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="883.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="810.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="813.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="813.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="816.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1171.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1171.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1169.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1169.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="813.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="810.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="883.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="883.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1169.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1169.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1003.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1003.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1000.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1027.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1027.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="1041.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="1041.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="899.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="896.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1006.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1055.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1055.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="896.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="899.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="915.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="918.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1055.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1055.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1051.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1051.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="1080.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="1080.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="921.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="918.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="538.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="541.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="915.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="918.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="918.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="921.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1250.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1250.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="1268.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="1268.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="918.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="915.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="541.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="538.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1268.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1268.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1343.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1340.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="639.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="633.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="1346.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1543.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1543.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="639.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1607.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1613.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1543.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1543.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1613.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1613.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1022.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1022.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1831.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1831.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1909.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1909.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2240.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2240.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1810.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1810.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1991.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1991.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1942.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1942.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1810.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1810.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="1991.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="1991.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="1770.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="1770.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="1874.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="1874.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="1619.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="1613.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1613.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1613.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1595.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1595.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1595.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1595.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="1595.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1595.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="1445.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="1445.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="1445.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="1445.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="1445.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="1445.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="1445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="1445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="1445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="1445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="1130.4" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="1128.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1613.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1619.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="1874.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="1874.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="1770.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="1770.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="1991.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="1991.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="1810.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="1810.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="1942.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="1942.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="1991.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="1991.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="1810.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="1810.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="2240.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="2240.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="1909.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="1909.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="1831.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="1831.0" y="382.0" curvePoint="false"/>
 <arcpath id="022" x="1022.0" y="326.0" curvePoint="false"/>
 <arcpath id="023" x="1022.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1128.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1131.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1460.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3428.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3428.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="3410.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="3410.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="3410.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="3410.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="3410.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="3410.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="1466.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="1463.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1463.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1463.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1466.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3410.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3410.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3410.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3410.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3410.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3410.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3428.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3428.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1128.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1125.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="347.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="353.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3539.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3539.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2340.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2340.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2340.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2340.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="353.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="353.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="353.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="359.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3770.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3770.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3770.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3770.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3770.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3770.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3770.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3770.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="3770.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="3770.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="3770.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="3770.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3770.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3770.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="3770.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="3770.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="3770.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="3770.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="3770.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="3770.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="3770.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="3770.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="3770.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="3770.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="3770.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="3770.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="3770.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="3770.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="3770.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="3770.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="3770.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="3770.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="3770.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="3770.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="3770.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="3770.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="3770.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="3770.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="3770.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="3770.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="3770.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="3770.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="3770.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="3770.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="1227.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="1218.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="353.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="353.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2340.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2340.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2340.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2340.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3539.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3539.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1463.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="466.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="463.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1023.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1023.0" y="106.0" curvePoint="false"/>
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
 <arcpath id="050" x="460.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="463.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="463.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="463.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="463.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="463.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
