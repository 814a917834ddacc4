<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.GKTask">
 <graphics><position x="2848.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="2973.0" y="60.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="1568.0" y="5670.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="2868.0" y="5450.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="2828.0" y="4460.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="2808.0" y="4130.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="2888.0" y="280.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1739.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="2926.0" y="500.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="1528.0" y="500.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="1768.0" y="3910.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="1608.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="388.0" y="720.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="2768.0" y="1050.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="1388.0" y="1050.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="1848.0" y="3690.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="1608.0" y="3470.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="1348.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1150.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="1629.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="328.0" y="1820.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="1928.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="1408.0" y="3250.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="1488.0" y="3030.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="608.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="980.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="588.0" y="2370.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="804.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="848.0" y="2590.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="1468.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="1754.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="1895.0" y="2700.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="1475.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="1127.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="1705.0" y="2700.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="1228.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1628.0" y="2920.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="2832.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="2012.0" y="2370.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="2091.0" y="1820.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1317.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="1308.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="1740.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="1388.0" y="1820.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="1590.0" y="1820.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="328.0" y="2040.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="1395.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="2032.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="148.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="2426.0" y="1820.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="1936.0" y="1600.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="2145.0" y="1600.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="2064.0" y="2150.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="1704.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="528.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="2360.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="2490.0" y="1600.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="2271.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="667.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="308.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="499.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="188.0" y="1050.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="3146.0" y="280.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="3065.0" y="500.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="2668.0" y="500.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="2108.0" y="3030.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="2748.0" y="830.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="168.0" y="4350.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="272.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="208.0" y="4680.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="2848.0" y="4680.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="2888.0" y="5230.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="248.0" y="4900.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="2868.0" y="4900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="108.0" y="5120.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="2668.0" y="170.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="2888.0" y="390.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="1568.0" y="610.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="1608.0" y="940.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="1715.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="1527.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="1622.0" y="1710.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="1535.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="608.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="608.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="1800.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="1803.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="1980.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="1328.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="948.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="948.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="1537.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="1048.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="1408.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="1619.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="1428.0" y="3360.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="2451.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="2221.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="1328.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="1248.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="1308.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="1228.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="1468.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="1642.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="1408.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="2120.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1887.0" y="1710.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="2378.0" y="1930.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="2032.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="1753.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="2046.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="1792.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="2047.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="2059.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="2388.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="1848.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="1428.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="1848.0" y="3800.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="308.0" y="610.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="308.0" y="940.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="188.0" y="1930.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="1868.0" y="4020.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="2891.0" y="170.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="3076.0" y="390.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="2668.0" y="610.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="2307.0" y="2810.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="2948.0" y="3140.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="2808.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="2988.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="2828.0" y="4570.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="2848.0" y="4790.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="2848.0" y="5010.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="2868.0" y="5340.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="1568.0" y="5560.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2988.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2982.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1754.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1751.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1285.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1285.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="1105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1519.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1519.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="887.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="887.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1104.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1104.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="894.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="894.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="915.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="915.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="2034.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="2034.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="1915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="1915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="2198.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="2198.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="2477.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="2477.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="2438.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="2438.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="2371.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="2371.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="1825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="1825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="2336.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="2336.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="1445.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="1445.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="1445.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="1445.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="1345.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="1345.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="1345.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="1345.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="2680.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="2683.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2903.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2903.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2680.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1345.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1345.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1445.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1445.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1445.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1445.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="2336.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="2336.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="2371.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="2371.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="2438.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="2438.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="2477.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="2477.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="2198.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="2198.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="1915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="1915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="2034.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="2034.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="915.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="915.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="894.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="894.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="1104.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="1104.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="887.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="887.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="1519.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="1519.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="1105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="1105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="1285.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="1285.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="1751.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="1754.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2903.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2903.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2906.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2941.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2941.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2900.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1543.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1543.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1543.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1546.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1583.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="403.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="403.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1580.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1586.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1605.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1605.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="1623.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="1623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1580.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="403.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="403.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1623.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1623.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2783.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2783.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1620.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1403.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1400.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="1730.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="1730.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1165.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1165.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="877.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="877.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1094.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1094.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="884.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="884.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="905.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="905.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="1727.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="1730.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1730.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1733.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1363.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1730.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1727.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="905.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="905.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="884.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="884.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="1094.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="1094.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="877.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="877.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="1165.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="1165.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1363.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1542.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1542.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1542.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1542.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1644.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1644.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1644.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1644.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1637.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1637.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1637.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1634.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="343.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1637.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1640.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1943.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1943.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1943.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1937.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1550.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1550.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="995.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="897.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="897.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1114.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1114.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="904.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="904.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="925.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="925.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1553.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1550.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1547.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="623.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="623.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1553.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="925.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="925.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="904.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="904.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1114.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1114.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="897.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="897.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="995.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="623.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="623.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="603.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="603.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="819.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="819.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="603.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="603.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="620.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="819.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="819.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="626.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="620.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1509.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1509.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1025.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1025.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="1275.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="1275.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="1085.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="1085.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="1500.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1943.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1943.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1815.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1815.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="863.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="445.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="445.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="477.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="477.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1812.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1815.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1815.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1818.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1465.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1465.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1483.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1483.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1815.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1812.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="477.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="477.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="863.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1486.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1818.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1818.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1818.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1818.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1769.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1769.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1769.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1769.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1995.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1995.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1995.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1998.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1589.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1589.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1907.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1910.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1995.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1992.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1539.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1539.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1490.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1490.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1910.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1907.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1349.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1490.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1490.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1343.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="995.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1462.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1462.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1337.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1343.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1343.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1465.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1465.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1512.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1337.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="1462.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="1462.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="995.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="963.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="963.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="963.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="963.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1142.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1142.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1142.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1142.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="963.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="963.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="963.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="966.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1549.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1549.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1717.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1720.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="963.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="960.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1529.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1529.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1243.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1243.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1720.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1717.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1555.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1552.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1246.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1549.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1552.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1637.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1555.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1552.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1552.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1549.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1285.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1285.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1506.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1552.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1555.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1637.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1720.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1711.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1069.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1240.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1063.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="995.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="989.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="985.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1057.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1063.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1494.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1057.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="985.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="989.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="995.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1503.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="1500.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="1426.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1640.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1420.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1423.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="1423.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1420.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1640.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1503.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="1506.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="1628.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="1634.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1754.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1757.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1634.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1634.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1634.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1640.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="2955.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="2955.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="2955.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="2955.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="2955.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="2955.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="2955.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="2955.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="2955.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="2955.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="2955.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="2955.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="2955.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="2955.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="2955.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="2955.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="2955.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="2955.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="2955.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="2955.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="2955.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="2955.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="1949.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="1943.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1634.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1634.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="1665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="1665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1757.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1754.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="1440.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="1443.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="343.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="446.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="446.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="487.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="487.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="485.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="485.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="485.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="485.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="485.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="485.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="485.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="485.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="1137.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="1137.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="905.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="905.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="905.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="905.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="1405.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="1405.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="1586.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="1586.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="1544.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="1544.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="1446.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="1443.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="1443.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="1611.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1369.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2466.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2466.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2466.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2466.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2847.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2847.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2847.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2847.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2236.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2236.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2239.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2744.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2744.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="2647.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="2647.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="1585.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="1585.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="2051.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="2051.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="2016.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="2016.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="2027.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="2027.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2233.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2106.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2106.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2027.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2021.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1346.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2106.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2106.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2365.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1325.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1325.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1382.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1382.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1332.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1329.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1346.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2065.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2065.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2065.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2065.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2618.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="2618.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="2618.0" y="2860.0" curvePoint="false"/>
 <arcpath id="009" x="1875.0" y="2860.0" curvePoint="false"/>
 <arcpath id="010" x="1875.0" y="2912.0" curvePoint="false"/>
 <arcpath id="011" x="1875.0" y="2966.0" curvePoint="false"/>
 <arcpath id="012" x="1705.0" y="3022.0" curvePoint="false"/>
 <arcpath id="013" x="1705.0" y="3076.0" curvePoint="false"/>
 <arcpath id="014" x="1804.0" y="3132.0" curvePoint="false"/>
 <arcpath id="015" x="1804.0" y="3186.0" curvePoint="false"/>
 <arcpath id="016" x="1705.0" y="3242.0" curvePoint="false"/>
 <arcpath id="017" x="1705.0" y="3296.0" curvePoint="false"/>
 <arcpath id="018" x="1705.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="1705.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="1625.4" y="3462.0" curvePoint="false"/>
 <arcpath id="021" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1329.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1332.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1357.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1263.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1263.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1263.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1263.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1323.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1323.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1323.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1323.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1323.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1320.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1409.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1326.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1605.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1605.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1403.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1240.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1605.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1605.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1246.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="343.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1246.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1755.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1755.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="343.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1755.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1755.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1483.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1483.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1486.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2021.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2027.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1410.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1410.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2027.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2027.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1660.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1657.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1410.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1410.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1654.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1657.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1332.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1335.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1654.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1657.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1657.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1660.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2105.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2105.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2628.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="2628.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="2628.0" y="2864.0" curvePoint="false"/>
 <arcpath id="009" x="1885.0" y="2864.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="2912.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="2966.0" curvePoint="false"/>
 <arcpath id="012" x="1745.0" y="3022.0" curvePoint="false"/>
 <arcpath id="013" x="1745.0" y="3076.0" curvePoint="false"/>
 <arcpath id="014" x="1814.0" y="3132.0" curvePoint="false"/>
 <arcpath id="015" x="1814.0" y="3186.0" curvePoint="false"/>
 <arcpath id="016" x="1745.0" y="3242.0" curvePoint="false"/>
 <arcpath id="017" x="1745.0" y="3296.0" curvePoint="false"/>
 <arcpath id="018" x="1745.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="1745.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="1630.2" y="3462.0" curvePoint="false"/>
 <arcpath id="021" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1657.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1654.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1335.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1332.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1394.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="1423.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="163.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1420.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1426.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="2047.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="2047.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1420.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="163.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="163.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2047.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2047.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2135.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2135.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2135.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2132.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1951.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1951.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2135.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2138.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2160.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2160.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1951.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1951.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1899.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2160.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2160.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1905.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="405.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="405.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="405.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="405.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="467.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="467.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="436.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="436.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="1899.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="1902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1905.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2441.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2441.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1899.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="436.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="436.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="467.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="467.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="405.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="405.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="405.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="405.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2441.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2441.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2393.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2393.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2393.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2390.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1405.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1405.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1741.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1741.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="1967.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="1967.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="1559.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="1559.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="1723.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="1720.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2393.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2396.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1645.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1645.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2079.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2079.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1720.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1729.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="2044.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="2047.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2079.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2082.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2036.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2036.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2228.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2228.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2203.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2203.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="2203.0" y="2534.0" curvePoint="false"/>
 <arcpath id="009" x="1579.0" y="2534.0" curvePoint="false"/>
 <arcpath id="010" x="1579.0" y="2582.0" curvePoint="false"/>
 <arcpath id="011" x="1579.0" y="2636.0" curvePoint="false"/>
 <arcpath id="012" x="1882.0" y="2692.0" curvePoint="false"/>
 <arcpath id="013" x="1882.0" y="2746.0" curvePoint="false"/>
 <arcpath id="014" x="2050.0" y="2802.0" curvePoint="false"/>
 <arcpath id="015" x="2047.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1643.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2050.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2047.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2047.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2044.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1631.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1631.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="1596.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="1596.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="1554.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="1554.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="1585.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="1585.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="1615.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2047.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2050.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1643.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1720.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1723.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1762.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1768.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2079.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2076.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2026.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2026.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2218.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2218.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2193.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2193.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="2193.0" y="2530.0" curvePoint="false"/>
 <arcpath id="009" x="1569.0" y="2530.0" curvePoint="false"/>
 <arcpath id="010" x="1569.0" y="2582.0" curvePoint="false"/>
 <arcpath id="011" x="1569.0" y="2636.0" curvePoint="false"/>
 <arcpath id="012" x="1872.0" y="2692.0" curvePoint="false"/>
 <arcpath id="013" x="1872.0" y="2746.0" curvePoint="false"/>
 <arcpath id="014" x="1774.0" y="2802.0" curvePoint="false"/>
 <arcpath id="015" x="1768.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="995.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1001.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1862.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1862.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1768.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1768.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1768.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1768.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1641.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1641.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="1606.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="1606.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="1564.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="1564.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="1595.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="1595.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="1620.6" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1768.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1768.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="1862.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="1862.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="1001.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="995.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1406.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2061.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2061.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="543.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="543.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="2058.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="2061.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2061.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2064.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1719.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1719.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2061.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2058.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="543.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="543.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1719.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1719.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1807.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1807.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1807.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1804.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1265.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1265.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1265.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="1403.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1807.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1810.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1409.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2059.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2062.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2505.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2208.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2208.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2078.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="2078.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="2065.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="2062.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="349.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="2059.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="2062.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2062.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2065.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1865.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1865.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2375.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2375.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2062.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2059.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="349.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2375.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2375.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2074.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2074.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2074.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="2071.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2033.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2027.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2074.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="2077.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2286.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2286.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2027.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2033.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="2397.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="2403.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2286.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2286.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="2403.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="2403.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="682.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="682.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="2743.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="2743.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="3166.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="3166.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="2705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="2705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="2784.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="2784.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="2705.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="2705.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="2705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="2705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="2705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="2705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="2705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="2705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="2705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="2705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="2409.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="2403.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2403.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2403.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2385.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2385.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2385.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2385.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2638.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="2638.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="2638.0" y="2868.0" curvePoint="false"/>
 <arcpath id="009" x="1895.0" y="2868.0" curvePoint="false"/>
 <arcpath id="010" x="1895.0" y="2912.0" curvePoint="false"/>
 <arcpath id="011" x="1895.0" y="2966.0" curvePoint="false"/>
 <arcpath id="012" x="1785.0" y="3022.0" curvePoint="false"/>
 <arcpath id="013" x="1785.0" y="3076.0" curvePoint="false"/>
 <arcpath id="014" x="1824.0" y="3132.0" curvePoint="false"/>
 <arcpath id="015" x="1824.0" y="3186.0" curvePoint="false"/>
 <arcpath id="016" x="1785.0" y="3242.0" curvePoint="false"/>
 <arcpath id="017" x="1785.0" y="3296.0" curvePoint="false"/>
 <arcpath id="018" x="1785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="1785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="1635.0" y="3462.0" curvePoint="false"/>
 <arcpath id="021" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2403.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2409.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="2705.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="2705.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="2784.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="2784.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="2705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="2705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="3166.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="3166.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="2743.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="2743.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="2705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="2705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="682.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="682.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="1860.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1646.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1885.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1885.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="1885.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="1885.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="1885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="1885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="1866.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="1863.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="1863.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1866.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="1885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="1885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="1885.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="1885.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="1885.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="1885.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1646.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="1620.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="1443.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="1443.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1754.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1751.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="1185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="1185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="1185.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="1185.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="1437.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="1443.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1449.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="3210.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="3210.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="3210.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="3210.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="3210.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="3210.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="3210.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="3210.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="3210.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="3210.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="3210.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="3210.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="3210.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="3210.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="3210.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="3210.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="3210.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="3210.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="3210.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="3210.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="3210.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="3210.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="3210.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="3210.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="3210.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="3210.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="3210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="3210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="3210.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="3210.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="3210.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="3210.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="3210.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="3210.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="3210.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="3210.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="3210.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="3210.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="3210.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="3210.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="3210.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="3210.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="3210.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="3210.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="1412.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="1403.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1437.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="1185.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="1185.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="1185.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="1185.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1751.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1754.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="1866.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2783.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="2783.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="2765.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="2765.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="2765.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="2765.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="2765.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="2765.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="3176.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="3176.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="2765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="2765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="2794.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="2794.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="2765.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="2765.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="2765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="2765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="2765.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="2765.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="2765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="2765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="2765.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="2765.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="2765.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="2765.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="2765.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="2765.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="2765.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="2765.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="2765.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="2765.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="1945.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="1945.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="1845.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="1845.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="1845.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="1845.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="1845.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="1845.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="1845.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="1845.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="1845.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="1845.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="1705.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="1705.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="1705.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="1705.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="1860.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="1863.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="1786.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="1783.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1543.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1540.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="323.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="514.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="514.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="326.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="305.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="305.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="323.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="323.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="514.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="514.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="323.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1587.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1587.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2033.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2033.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="831.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="831.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="565.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="565.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="1397.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="203.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1397.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="206.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="203.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="298.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="298.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="200.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="337.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="200.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="206.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="457.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="457.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="805.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="805.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="805.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="805.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="805.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="805.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="805.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="805.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="1245.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="1245.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="1245.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="1245.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="1245.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="1245.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="1245.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="1245.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="1245.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="1245.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="1662.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="1662.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="1505.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="1505.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="1505.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="1505.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="1780.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="1783.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="200.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="337.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1783.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="1783.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="1880.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="1883.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2941.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2941.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2986.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2986.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2905.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2905.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3080.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3080.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2905.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2905.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="2960.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="2960.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2905.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2905.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="2905.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="2905.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3186.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3186.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2905.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2905.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="2905.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="2905.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="2905.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="2905.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="2905.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="2905.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="2905.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="2905.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="2905.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="2905.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="2905.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="2905.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="2905.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="2905.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="2905.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="2905.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="2905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="2905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="2905.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="2905.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="2005.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="2005.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="2005.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="2005.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="2005.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="2005.0" y="3186.0" curvePoint="false"/>
 <arcpath id="050" x="2005.0" y="3242.0" curvePoint="false"/>
 <arcpath id="051" x="2005.0" y="3296.0" curvePoint="false"/>
 <arcpath id="052" x="2005.0" y="3352.0" curvePoint="false"/>
 <arcpath id="053" x="2005.0" y="3406.0" curvePoint="false"/>
 <arcpath id="054" x="2005.0" y="3462.0" curvePoint="false"/>
 <arcpath id="055" x="2005.0" y="3516.0" curvePoint="false"/>
 <arcpath id="056" x="2075.0" y="3572.0" curvePoint="false"/>
 <arcpath id="057" x="2075.0" y="3626.0" curvePoint="false"/>
 <arcpath id="058" x="2033.0" y="3682.0" curvePoint="false"/>
 <arcpath id="059" x="2033.0" y="3736.0" curvePoint="false"/>
 <arcpath id="060" x="2054.0" y="3792.0" curvePoint="false"/>
 <arcpath id="061" x="2054.0" y="3846.0" curvePoint="false"/>
 <arcpath id="062" x="2005.0" y="3902.0" curvePoint="false"/>
 <arcpath id="063" x="2005.0" y="3956.0" curvePoint="false"/>
 <arcpath id="064" x="1886.0" y="4012.0" curvePoint="false"/>
 <arcpath id="065" x="1883.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1883.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="1883.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="2820.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2988.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2988.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2906.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2906.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1649.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2294.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2294.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="2045.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="2045.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1745.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1745.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="2223.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="2223.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="2248.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="2248.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="2605.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="2605.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="2685.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="2685.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="2605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="2605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="2667.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="2667.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="2764.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="2764.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="2605.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="2605.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="3146.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="3146.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="2723.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="2723.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="2605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="2605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="2605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="2605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="2605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="2605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="2605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="2605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="2705.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="2705.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="2705.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="2705.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="2705.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="2705.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="2445.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="2445.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="2445.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="2445.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="2445.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="2445.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="2445.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="2445.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="2903.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="2906.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2906.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2909.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3161.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3161.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2906.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2903.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2445.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2445.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2445.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2445.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="2445.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="2445.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="2445.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="2445.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="2705.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="2705.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="2705.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="2705.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="2705.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="2705.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="2605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="2605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="2605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="2605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="2605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="2605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="2605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="2605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="2723.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="2723.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3146.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3146.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="2605.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="2605.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="2764.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="2764.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="2667.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="2667.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="2605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="2605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="2685.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="2685.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="2605.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="2605.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="2248.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="2248.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="2223.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="2223.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="1745.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="1745.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="2045.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="2045.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="2294.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="2294.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="1649.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3161.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3161.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3091.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3091.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3091.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3094.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3080.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3080.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3091.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3088.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2683.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2680.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2625.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2625.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="2625.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="2625.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="2505.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="2505.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="2505.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="2505.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="2505.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="2505.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="2505.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="2505.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="2713.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="2713.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="3136.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="3136.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="2539.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="2539.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="2754.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="2754.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="2657.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="2657.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="1705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="1705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="2347.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="2347.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="2046.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="2046.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="2238.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="2238.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="2213.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="2213.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="1605.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="1605.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="1913.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="1910.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2763.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2763.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1910.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1913.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="2319.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="2322.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2763.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2763.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="2645.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="2645.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="2645.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="2645.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="2645.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="2645.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="2645.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="2645.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="2733.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="2733.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="3156.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="3156.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="2645.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="2645.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="2774.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="2774.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="2677.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="2677.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="2645.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="2645.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="2695.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="2695.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="2645.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="2645.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="2258.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="2258.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="2233.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="2233.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="1785.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="1785.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="2055.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="2055.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="2325.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="2322.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1754.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1757.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2319.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2322.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2322.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2325.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2105.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2105.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="2123.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="2123.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2322.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2319.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1757.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1754.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="2123.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="2960.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="2963.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3080.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3080.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2996.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2996.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2945.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2945.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3090.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3090.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2945.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2945.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="2970.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="2970.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2945.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2945.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2945.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2945.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="2945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="2945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3196.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3196.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2945.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2945.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="2945.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="2945.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="2945.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="2945.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="2945.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="2945.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="2945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="2945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="2945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="2945.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="2945.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="2945.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="2945.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="2945.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="2945.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="2945.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="2945.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="2945.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="2945.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="2945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="2945.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="2945.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="2945.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="2945.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="2966.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="2963.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2963.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="2963.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="2945.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="2945.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="2945.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="2945.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="2945.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="2945.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="2945.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="2945.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="2945.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="2945.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="2945.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="2945.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="2945.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="2945.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="2945.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="2945.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="2826.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="2823.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="2820.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="2823.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="183.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="183.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="2820.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="2825.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="2825.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="2843.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="2843.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="2820.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="183.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="183.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="3000.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="3003.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="287.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="287.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="3003.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="3003.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="3006.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="3373.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="3373.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="3373.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="3373.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="3373.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="3373.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="3373.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="3373.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="3373.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="3373.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="3373.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="3373.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="3373.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="3373.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="3373.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="3373.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="3373.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="3373.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="3373.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="3373.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="3373.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="3373.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="3373.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="3373.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="3373.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="3373.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="3373.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="3373.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="3373.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="3373.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="3373.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="3373.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="3373.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="3373.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="3373.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="3373.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="3373.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="3373.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="3373.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="3373.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="3373.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="3373.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="3373.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="3373.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="3373.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="3373.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="3373.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="3373.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="3373.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="3373.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="3373.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="3373.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="3373.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="3373.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="3373.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="3373.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="3373.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="3373.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="3373.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="3373.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="3373.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="3373.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="3373.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="3373.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="3373.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="3373.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="3373.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="3373.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="3373.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="3373.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="3373.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="3373.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="3373.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="3373.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="2994.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="2988.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="3003.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="287.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="287.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="2843.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="2843.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="2843.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="2840.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="223.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="223.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="2846.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="2863.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="2863.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="2863.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="2860.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="263.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="263.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="2866.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="2883.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="263.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="263.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="2860.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="2866.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="2860.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="2866.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="2903.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="2903.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="2860.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="123.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="2903.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="2886.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="223.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="223.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="205.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="205.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="205.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="205.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="216.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="216.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="205.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="205.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="2880.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="2883.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="2883.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="1586.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2863.0" y="106.0" curvePoint="false"/>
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
 <arcpath id="050" x="65.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="65.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="65.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="65.0" y="2966.0" curvePoint="false"/>
 <arcpath id="054" x="65.0" y="3022.0" curvePoint="false"/>
 <arcpath id="055" x="65.0" y="3076.0" curvePoint="false"/>
 <arcpath id="056" x="65.0" y="3132.0" curvePoint="false"/>
 <arcpath id="057" x="65.0" y="3186.0" curvePoint="false"/>
 <arcpath id="058" x="65.0" y="3242.0" curvePoint="false"/>
 <arcpath id="059" x="65.0" y="3296.0" curvePoint="false"/>
 <arcpath id="060" x="65.0" y="3352.0" curvePoint="false"/>
 <arcpath id="061" x="65.0" y="3406.0" curvePoint="false"/>
 <arcpath id="062" x="65.0" y="3462.0" curvePoint="false"/>
 <arcpath id="063" x="65.0" y="3516.0" curvePoint="false"/>
 <arcpath id="064" x="65.0" y="3572.0" curvePoint="false"/>
 <arcpath id="065" x="65.0" y="3626.0" curvePoint="false"/>
 <arcpath id="066" x="65.0" y="3682.0" curvePoint="false"/>
 <arcpath id="067" x="65.0" y="3736.0" curvePoint="false"/>
 <arcpath id="068" x="65.0" y="3792.0" curvePoint="false"/>
 <arcpath id="069" x="65.0" y="3846.0" curvePoint="false"/>
 <arcpath id="070" x="65.0" y="3902.0" curvePoint="false"/>
 <arcpath id="071" x="65.0" y="3956.0" curvePoint="false"/>
 <arcpath id="072" x="65.0" y="4012.0" curvePoint="false"/>
 <arcpath id="073" x="65.0" y="4066.0" curvePoint="false"/>
 <arcpath id="074" x="65.0" y="4122.0" curvePoint="false"/>
 <arcpath id="075" x="65.0" y="4176.0" curvePoint="false"/>
 <arcpath id="076" x="65.0" y="4232.0" curvePoint="false"/>
 <arcpath id="077" x="65.0" y="4286.0" curvePoint="false"/>
 <arcpath id="078" x="65.0" y="4342.0" curvePoint="false"/>
 <arcpath id="079" x="65.0" y="4396.0" curvePoint="false"/>
 <arcpath id="080" x="65.0" y="4452.0" curvePoint="false"/>
 <arcpath id="081" x="65.0" y="4506.0" curvePoint="false"/>
 <arcpath id="082" x="65.0" y="4562.0" curvePoint="false"/>
 <arcpath id="083" x="65.0" y="4616.0" curvePoint="false"/>
 <arcpath id="084" x="65.0" y="4672.0" curvePoint="false"/>
 <arcpath id="085" x="65.0" y="4726.0" curvePoint="false"/>
 <arcpath id="086" x="65.0" y="4782.0" curvePoint="false"/>
 <arcpath id="087" x="65.0" y="4836.0" curvePoint="false"/>
 <arcpath id="088" x="65.0" y="4892.0" curvePoint="false"/>
 <arcpath id="089" x="65.0" y="4946.0" curvePoint="false"/>
 <arcpath id="090" x="65.0" y="5002.0" curvePoint="false"/>
 <arcpath id="091" x="65.0" y="5056.0" curvePoint="false"/>
 <arcpath id="092" x="65.0" y="5112.0" curvePoint="false"/>
 <arcpath id="093" x="65.0" y="5166.0" curvePoint="false"/>
 <arcpath id="094" x="65.0" y="5222.0" curvePoint="false"/>
 <arcpath id="095" x="65.0" y="5276.0" curvePoint="false"/>
 <arcpath id="096" x="65.0" y="5332.0" curvePoint="false"/>
 <arcpath id="097" x="65.0" y="5386.0" curvePoint="false"/>
 <arcpath id="098" x="65.0" y="5442.0" curvePoint="false"/>
 <arcpath id="099" x="65.0" y="5496.0" curvePoint="false"/>
 <arcpath id="100" x="1580.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="1583.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="1583.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="1583.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
