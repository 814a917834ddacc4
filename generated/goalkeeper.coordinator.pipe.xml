<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.GKTask">
 <graphics><position x="1453.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="1578.0" y="60.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="773.0" y="5670.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="1488.0" y="5450.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="1418.0" y="4460.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="1383.0" y="4130.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="1523.0" y="280.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="648.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="3201.0" y="500.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="2676.0" y="500.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="2826.0" y="3910.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="2756.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="2241.0" y="720.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="5425.0" y="1050.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="4210.0" y="1050.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="4895.0" y="3690.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="4565.0" y="3470.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="4140.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="3860.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="4391.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="6001.0" y="1820.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="7086.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="6871.0" y="3250.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="7011.0" y="3030.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="6191.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="6443.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="6156.0" y="2370.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="6372.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="6311.0" y="2590.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="6976.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="6976.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="7263.0" y="2700.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="6863.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="6675.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="7093.0" y="2700.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="6616.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="7226.0" y="2920.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="5584.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="4534.0" y="2370.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="4750.0" y="1820.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="4027.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="4070.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="4490.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="4210.0" y="1820.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="4412.0" y="1820.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="3525.0" y="2040.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="4175.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="4824.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="3420.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="5085.0" y="1820.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="4698.0" y="1600.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="4907.0" y="1600.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="4814.0" y="2150.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="4496.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="3695.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="5100.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="5242.0" y="1600.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="5140.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="3834.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="2161.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="2352.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="2101.0" y="1050.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="1781.0" y="280.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="8329.0" y="500.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="8071.0" y="500.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="7781.0" y="3030.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="8121.0" y="830.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="123.0" y="4350.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="227.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="8715.0" y="4680.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="9435.0" y="4680.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="9505.0" y="5230.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="8755.0" y="4900.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="9470.0" y="4900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="8660.0" y="5120.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="1288.0" y="170.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="1523.0" y="390.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="2716.0" y="610.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="2756.0" y="940.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="4552.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="4274.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="4384.0" y="1710.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="6726.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="6191.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="6191.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="6991.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="7046.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="7191.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="6761.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="6480.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="6473.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="6970.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="6511.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="6871.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="7156.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="6906.0" y="3360.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="5188.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="4973.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="4105.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="3995.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="4070.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="3960.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="4350.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="4419.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="4245.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="4867.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="4649.0" y="1710.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="4861.0" y="1930.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="4699.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="4420.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="4873.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="4539.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="4530.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="4930.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="5270.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="4895.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="4280.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="4895.0" y="3800.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="2161.0" y="610.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="2161.0" y="940.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="2101.0" y="1930.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="2881.0" y="4020.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="1523.0" y="170.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="1711.0" y="390.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="8071.0" y="610.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="7561.0" y="2810.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="8201.0" y="3140.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="1383.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="1608.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="1418.0" y="4570.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="9435.0" y="4790.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="9435.0" y="5010.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="9470.0" y="5340.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="773.0" y="5560.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1593.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1587.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1303.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1303.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="663.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="660.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="460.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="460.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="415.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="415.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="415.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="415.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="715.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="715.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="715.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="715.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="810.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="810.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="855.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="855.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="955.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="955.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="955.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="955.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="955.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="955.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="955.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="955.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="680.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="680.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="680.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="680.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="680.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="680.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="610.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="610.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="565.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="565.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="565.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="565.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="565.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="565.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="1300.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="1303.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1303.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1306.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1538.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1538.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1303.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1300.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="565.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="565.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="565.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="565.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="565.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="565.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="610.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="610.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="680.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="680.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="680.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="680.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="680.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="680.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="955.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="955.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="955.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="955.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="955.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="955.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="955.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="955.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="855.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="855.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="810.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="810.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="715.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="715.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="715.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="715.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="415.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="415.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="415.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="415.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="460.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="460.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="660.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="663.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1538.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1538.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1538.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1538.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1538.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1541.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3216.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3216.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1538.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1535.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2691.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2691.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2691.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2694.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2731.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2731.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2256.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2256.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2728.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2731.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2731.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2734.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2753.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2771.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2771.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2731.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2728.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2256.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2256.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2771.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2771.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2771.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2771.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2771.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2774.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5440.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5440.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2771.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2768.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4225.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4225.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4222.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="4567.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="4567.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3875.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3875.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3757.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3757.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3757.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3757.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3757.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3757.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3757.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3757.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="3757.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="3757.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="3657.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="3657.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3657.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3657.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="3617.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="3617.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="3617.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="3617.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="3617.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="3617.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="3617.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="3617.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="3617.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="3617.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="4564.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="4567.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4567.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4570.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4137.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4137.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="4155.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="4155.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4567.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4564.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3617.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3617.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="3617.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="3617.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="3617.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="3617.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="3617.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="3617.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="3617.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="3617.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="3657.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="3657.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="3657.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="3657.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="3757.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="3757.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="3757.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="3757.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="3757.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="3757.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="3757.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="3757.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="3757.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="3757.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="3875.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="3875.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4155.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4155.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4289.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4289.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4289.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4289.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4406.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4406.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4406.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4406.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4399.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4396.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6016.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6016.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4402.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7101.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7101.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7101.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7095.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="6741.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="6741.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6458.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6458.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6460.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6460.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6662.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6662.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6467.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6467.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6488.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6488.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6308.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6308.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6744.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6741.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6741.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="6738.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6188.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6188.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6206.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6206.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6741.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="6744.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6308.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6308.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6488.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6488.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="6467.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="6467.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="6662.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="6662.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="6460.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="6460.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="6458.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="6458.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6206.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="6206.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="6206.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="6206.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6206.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6203.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6171.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6171.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6206.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6209.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6387.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6387.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6171.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6171.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6203.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6206.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6387.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6387.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6209.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6206.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6326.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6332.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6203.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6206.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6206.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6209.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6610.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6610.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="6473.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="6473.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="6738.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="6738.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="6548.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="6548.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="7023.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="7026.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6206.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6203.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6332.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6326.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7101.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7101.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="7006.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="7006.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6326.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6326.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6058.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6058.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6058.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6058.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6058.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6058.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6058.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6058.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6058.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6058.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="7003.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="7006.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7006.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7009.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6973.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6973.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6991.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6991.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7006.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7003.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6058.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6058.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6058.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6058.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="6058.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="6058.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="6058.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="6058.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="6058.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="6058.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="6326.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="6326.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6991.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="6994.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="7061.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="7061.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7061.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="7061.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6991.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6991.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6991.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6991.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="7206.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="7206.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7206.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7209.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7118.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7118.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7275.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7278.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7206.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7203.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6723.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6723.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="6878.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="6878.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7278.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7275.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6782.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6776.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6878.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6878.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6776.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6776.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6458.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6458.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6850.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6850.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="6770.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="6776.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6776.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6776.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="6973.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="6973.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7035.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7026.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6776.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6770.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="6850.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="6850.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6458.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6458.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6991.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="6988.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="6495.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="6495.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6495.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6495.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6690.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6690.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6690.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6690.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6488.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6488.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6488.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6491.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6793.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6793.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7111.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7108.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6488.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6485.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6620.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6620.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="6631.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="6631.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7108.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7117.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6988.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6985.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6631.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6634.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6982.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6985.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7241.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7247.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="6988.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="6985.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6985.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6982.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="6688.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="6688.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7029.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7026.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6985.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6988.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7247.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7241.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7108.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7111.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6532.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6526.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6631.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6628.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6526.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6526.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6458.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6452.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6433.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6433.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="6520.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="6526.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6526.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6526.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="6508.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="6508.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7017.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7026.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6526.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6520.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="6433.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="6433.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6452.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6458.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7026.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="7023.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="6889.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="6886.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7241.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7238.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="6828.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="6828.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="6883.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="6886.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6886.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="6886.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="6886.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="6886.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6886.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="6883.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="6828.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="6828.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="7238.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="7241.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7026.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="7029.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="7171.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="7171.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="663.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="666.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="855.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="7165.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="7171.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7171.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7177.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="7413.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="7413.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="7413.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="7413.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="7413.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="7413.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="7413.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="7413.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="7413.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="7413.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="7413.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="7413.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="7413.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="7413.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="7413.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="7413.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="7413.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="7413.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="7413.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="7413.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="7413.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="7413.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="7107.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="7101.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7171.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7165.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="855.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="666.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="663.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6886.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="6886.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="6918.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="6921.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6016.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6016.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="5998.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="5998.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="6098.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="6098.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="6098.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="6098.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="6098.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="6098.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="6098.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="6098.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="6098.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="6098.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="6600.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="6600.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="6353.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="6353.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="6353.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="6353.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="6353.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="6353.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="6868.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="6868.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="7049.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="7049.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="7007.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="7007.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="6924.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="6921.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6921.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="6921.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="4592.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4155.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4161.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5203.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5203.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5203.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5203.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5599.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5599.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5599.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5599.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4988.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4988.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4988.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4991.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5403.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5403.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="5130.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="5130.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="4527.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="4527.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="4801.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="4801.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="4682.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="4682.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="4549.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="4549.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4988.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4985.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4765.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4765.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4549.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4543.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4123.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4120.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4765.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4765.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4848.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4848.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="4102.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="4102.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="4102.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="4102.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="4102.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="4102.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="4102.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="4102.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="4117.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="4120.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4042.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4039.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4117.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4120.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4120.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4123.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5097.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5097.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5097.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5097.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5097.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5097.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="4822.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="4822.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4707.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4707.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4707.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4707.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4707.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4707.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4707.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4707.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4577.6" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4120.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4117.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4039.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4042.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4155.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4149.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4010.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4010.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4010.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4010.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4085.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4085.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4085.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4085.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4085.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4085.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4085.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4082.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4231.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4225.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4085.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4088.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4427.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4427.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4225.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="3972.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3975.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4427.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4427.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="3978.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="3975.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3540.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3540.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="3972.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="3975.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3975.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="3978.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4487.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4487.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="4505.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="4505.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3975.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="3972.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3540.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3540.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4505.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="4505.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4365.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4365.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4368.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4543.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4549.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4365.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4362.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4190.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4190.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4549.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4549.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4437.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4434.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4190.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4190.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4431.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4434.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4042.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4045.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4431.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4434.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4434.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4437.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5137.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5137.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5137.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5137.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5137.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5137.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="4892.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="4892.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4747.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4747.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4747.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4747.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4747.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4747.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4747.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4747.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4582.4" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4434.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4431.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4042.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4216.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="4260.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="4260.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3435.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3435.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="4257.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="4260.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4260.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4263.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4597.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4597.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="4839.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="4839.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4260.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4257.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3435.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3435.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4839.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4839.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4882.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4882.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4882.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4879.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4713.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4713.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4882.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4885.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4922.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4922.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4713.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4713.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4661.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4664.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4922.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4922.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4667.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4664.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6326.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6320.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3572.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3572.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3572.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3572.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3572.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3572.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3572.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3572.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="3654.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="3654.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="3472.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="3472.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3472.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3472.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4661.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4664.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4664.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4667.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5100.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5100.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4664.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4661.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3472.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3472.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="3472.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="3472.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="3654.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="3654.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="3572.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="3572.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="3572.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="3572.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="3572.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="3572.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="3572.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="3572.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="6320.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="6326.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5100.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="5100.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4876.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4876.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4876.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4873.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4242.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4242.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="4242.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="4242.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="4242.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="4242.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="4521.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="4521.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="4744.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="4744.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="4219.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="4219.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="7105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="7108.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4876.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4879.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4632.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4632.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="4829.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="4829.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7108.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4717.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4714.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4829.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="4832.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4702.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4702.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="4857.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="4857.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="4857.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="4857.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="4382.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="4382.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="4382.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="4382.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="4711.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="4714.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7241.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7241.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4717.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4714.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4714.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4711.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="4417.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="4417.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="4487.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="4487.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="4382.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="4382.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="4382.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="4382.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="4382.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="4382.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="4568.0" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4714.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4717.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7241.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7241.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7108.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7099.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4435.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4435.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4829.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="4826.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4692.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4692.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="4787.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="4787.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="4787.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="4787.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="4312.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="4312.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="4312.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="4312.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="4429.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="4435.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6458.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6464.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="7250.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="7250.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="4441.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="4435.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4435.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4435.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="4487.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="4487.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="4527.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="4527.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="4452.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="4452.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="4452.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="4452.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="4452.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="4452.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="4572.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4435.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4441.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="7250.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="7250.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6464.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6458.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4228.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="4888.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="4888.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3710.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3710.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="4885.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="4888.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4888.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4891.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4487.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4487.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="4511.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="4511.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4888.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4885.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3710.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3710.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4511.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4511.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4554.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4554.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4551.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4027.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4027.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="4027.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="4027.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="4225.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="4225.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4557.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5257.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5257.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4231.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4542.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4545.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5257.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5257.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4960.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4960.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="4737.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="4737.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="4548.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="4545.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3540.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3546.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="4542.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="4545.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4545.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4548.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4927.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4927.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="5115.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="5115.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4545.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4542.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3546.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3540.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5115.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="5115.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4945.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4945.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4942.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4555.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4549.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4945.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4948.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="5155.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="5155.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4549.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4555.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5279.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5285.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5155.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="5155.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5285.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3849.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3849.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5377.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5377.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="5450.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="5450.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="5888.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="5888.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="5377.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="5377.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="5413.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="5413.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="5377.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="5377.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="5377.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="5377.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="5425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="5425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="5377.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="5377.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="5486.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="5486.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="5291.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="5285.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5285.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5267.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5267.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5267.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5267.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5267.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5267.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="4962.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="4962.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4787.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4787.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4787.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4787.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4787.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4787.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4787.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4787.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4587.2" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4580.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5285.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5291.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="5486.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="5486.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="5377.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="5377.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="5425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="5425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="5377.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="5377.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="5377.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="5377.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="5413.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="5413.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="5377.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="5377.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="5888.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="5888.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="5450.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="5450.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="5377.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="5377.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="3849.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="3849.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4580.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="4583.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="4907.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="4910.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7241.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7244.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="7318.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="7318.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="7341.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="7341.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="7318.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="7318.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="7318.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="7318.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="7318.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="7318.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="4913.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="4910.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4910.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4910.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="4910.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="4910.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4910.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4913.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="7318.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="7318.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="7318.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="7318.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="7318.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="7318.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="7341.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="7341.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="7318.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="7318.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="7244.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="7241.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4580.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="4577.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="4295.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="4295.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="663.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="660.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="495.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="495.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="495.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="495.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="495.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="495.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="495.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="495.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="495.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="495.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="4289.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="4295.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4295.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4301.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="8468.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="8468.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="8468.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="8468.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="8468.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="8468.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="8468.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="8468.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="8468.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="8468.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="8468.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="8468.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="8468.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="8468.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="8468.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="8468.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="8468.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="8468.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="8468.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="8468.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="8468.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="8468.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="8468.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="8468.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="8468.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="8468.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="8468.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="8468.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="8468.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="8468.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="8468.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="8468.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="8468.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="8468.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="8468.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="8468.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="8468.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="8468.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="8468.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="8468.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="8468.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="8468.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="8468.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="8468.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="4234.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="4225.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4295.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4289.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="495.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="495.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="495.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="495.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="495.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="495.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="495.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="495.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="495.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="495.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="660.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="663.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4910.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="4910.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="4913.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="4910.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5440.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5440.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5422.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5422.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5422.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5422.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="5422.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="5422.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="5460.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="5460.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="5898.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="5898.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="5422.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="5422.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="5423.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="5423.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="5422.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="5422.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="5422.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="5422.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="5435.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="5435.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="5422.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="5422.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="5496.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="5496.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="5595.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="5595.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="5422.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="5422.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="5422.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="5422.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="5422.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="5422.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="5007.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="5007.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="4892.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="4892.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="4892.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="4892.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="4892.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="4892.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="4892.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="4892.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="4892.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="4892.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="4707.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="4707.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="4707.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="4707.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="4907.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="4910.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4910.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="4910.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="2844.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="2841.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2691.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2688.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2176.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2176.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2367.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2367.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2179.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2176.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2176.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2173.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2158.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2158.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2176.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2176.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2176.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2179.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2367.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2367.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2176.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2176.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2176.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2176.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2176.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2179.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2673.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2673.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2638.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2638.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="2313.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="2313.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="2313.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="2313.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="2313.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="2313.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="2313.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="2313.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="2313.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="2313.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="4219.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="4225.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2176.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2173.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2116.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2116.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4225.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4219.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2119.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2116.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2116.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="2116.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2098.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2098.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="2098.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="2098.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="2098.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="2098.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="2098.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="2098.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="2098.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="2098.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="2098.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="2098.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="2098.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="2098.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="2113.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="2116.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3540.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3534.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="2119.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="2116.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2116.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2113.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2203.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2203.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2203.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="2203.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="2203.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="2203.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="2203.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2203.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2203.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="2403.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="2403.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="2403.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="2403.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="2403.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="2403.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="2403.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="2403.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="2543.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="2543.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="2543.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="2543.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="2543.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="2543.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="2543.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="2543.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="2543.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="2543.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="2638.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="2638.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="2638.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="2638.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="2638.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="2638.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="2838.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="2841.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2116.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2119.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3534.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3540.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2841.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="2841.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="2893.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="2896.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3216.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3216.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3198.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3198.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3198.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3198.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3198.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3198.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3198.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3198.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3198.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3198.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3198.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3198.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3198.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3198.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3198.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3198.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3198.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3198.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3198.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3198.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="3198.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="3198.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3198.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3198.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="3198.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="3198.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="3198.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="3198.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="3198.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="3198.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="3198.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="3198.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="3198.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="3198.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="3198.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="3198.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="3198.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="3198.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="3198.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="3198.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="3198.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="3198.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="2943.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="2943.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="2943.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="2943.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="2943.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="2943.0" y="3186.0" curvePoint="false"/>
 <arcpath id="050" x="2943.0" y="3242.0" curvePoint="false"/>
 <arcpath id="051" x="2943.0" y="3296.0" curvePoint="false"/>
 <arcpath id="052" x="2943.0" y="3352.0" curvePoint="false"/>
 <arcpath id="053" x="2943.0" y="3406.0" curvePoint="false"/>
 <arcpath id="054" x="2943.0" y="3462.0" curvePoint="false"/>
 <arcpath id="055" x="2943.0" y="3516.0" curvePoint="false"/>
 <arcpath id="056" x="2943.0" y="3572.0" curvePoint="false"/>
 <arcpath id="057" x="2943.0" y="3626.0" curvePoint="false"/>
 <arcpath id="058" x="2943.0" y="3682.0" curvePoint="false"/>
 <arcpath id="059" x="2943.0" y="3736.0" curvePoint="false"/>
 <arcpath id="060" x="2943.0" y="3792.0" curvePoint="false"/>
 <arcpath id="061" x="2943.0" y="3846.0" curvePoint="false"/>
 <arcpath id="062" x="2955.0" y="3902.0" curvePoint="false"/>
 <arcpath id="063" x="2955.0" y="3956.0" curvePoint="false"/>
 <arcpath id="064" x="2899.0" y="4012.0" curvePoint="false"/>
 <arcpath id="065" x="2896.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2896.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="2896.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="1395.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="1398.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1593.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1593.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1538.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1538.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7241.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7235.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="855.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="905.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="905.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="1035.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="1035.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1035.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1035.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="1240.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="1240.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="1240.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="1240.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="1240.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="1240.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="1240.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="1240.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="1240.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="1240.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="1240.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="1240.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="1240.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="1240.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="1240.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="1240.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="1240.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="1240.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="1240.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="1240.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="1240.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="1240.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="1240.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="1325.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="1325.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="1325.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="1325.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="1325.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="1325.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="1170.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="1170.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="1170.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="1170.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="1170.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="1170.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="1170.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="1170.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="1535.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="1538.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1538.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1541.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1796.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1796.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1538.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1535.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1170.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1170.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1170.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1170.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1170.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1170.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1170.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1170.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1325.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1325.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1325.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1325.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1325.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1325.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1240.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1240.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="1240.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="1240.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1240.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1240.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="1240.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="1240.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="1240.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="1240.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="1240.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="1240.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="1240.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="1240.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="1240.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="1240.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="1240.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="1240.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="1240.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="1240.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="1240.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="1240.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="1240.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="1035.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="1035.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="1035.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="1035.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="905.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="905.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="855.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="855.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="7235.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="7241.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1796.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1796.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1726.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1726.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1726.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1729.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8344.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8344.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1726.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1723.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8086.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8086.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8086.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="8086.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="8086.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="8083.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="7998.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="7998.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="7998.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="7998.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="7998.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="7998.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="7938.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="7938.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="7938.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="7938.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="7938.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="7938.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="7938.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="7938.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="7938.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="7938.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="7938.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="7938.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="7938.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="7938.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="7938.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="7938.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="7818.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="7818.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="7558.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="7558.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="7558.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="7558.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="7558.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="7558.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="7663.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="7663.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="7663.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="7663.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="7503.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="7503.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="7281.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="7278.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="8089.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="8118.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="8118.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="8136.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="8136.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7278.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7281.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="7573.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="7576.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8136.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="8136.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="8118.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="8118.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="8033.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="8033.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="8033.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="8033.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="8033.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="8033.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="8033.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="8033.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="8033.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="8033.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="8033.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="8033.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="8033.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="8033.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="8033.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="8033.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="8033.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="8033.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="8033.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="8033.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="8033.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="8033.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="8033.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="8033.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="7738.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="7738.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="7738.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="7738.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="7608.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="7608.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="7608.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="7608.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="7579.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="7576.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="663.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="666.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="7573.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="7576.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7576.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7579.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7778.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7778.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7796.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7796.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7576.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7573.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="666.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="663.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7796.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="7796.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="8213.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="8216.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8344.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8344.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="8389.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="8389.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="8198.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="8198.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="8453.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="8453.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="8198.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="8198.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="8198.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="8198.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="8198.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="8198.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="8198.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="8198.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="8198.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="8198.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="8198.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="8198.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="8198.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="8198.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="8198.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="8198.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="8198.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="8198.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="8198.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="8198.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="8198.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="8198.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="8198.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="8198.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="8198.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="8198.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="8198.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="8198.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="8198.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="8198.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="8198.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="8198.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="8198.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="8198.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="8198.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="8198.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="8198.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="8198.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="8198.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="8198.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="8219.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="8216.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8216.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="8216.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="8198.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="8198.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="8198.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="8198.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="8198.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="8198.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="8198.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="8198.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="8198.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="8198.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="8198.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="8198.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="8198.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="8198.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="8198.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="8198.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="1401.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="1398.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1398.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="1395.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="1398.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="1398.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="138.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="138.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="1395.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="1398.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1398.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1401.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="1415.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="1415.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="1433.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="1433.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1398.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1395.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="138.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="138.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1398.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="1401.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="242.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="242.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="1623.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="8582.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="8582.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="8582.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="8582.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="8582.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="8582.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="8582.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="8582.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="8582.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="8582.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="8582.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="8582.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="8582.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="8582.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="8582.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="8582.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="8582.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="8582.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="8582.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="8582.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="8582.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="8582.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="8582.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="8582.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="8582.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="8582.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="8582.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="8582.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="8582.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="8582.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="8582.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="8582.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="8582.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="8582.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="8582.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="8582.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="8582.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="8582.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="8582.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="8582.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="8582.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="8582.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="8582.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="8582.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="8582.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="8582.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="8582.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="8582.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="8582.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="8582.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="8582.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="8582.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="8582.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="8582.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="8582.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="8582.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="8582.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="8582.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="8582.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="8582.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="8582.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="8582.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="8582.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="8582.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="8582.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="8582.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="8582.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="8582.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="8582.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="8582.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="8582.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="8582.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="8582.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="8582.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="1599.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="1593.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1623.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="242.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="242.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1433.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="1433.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="1433.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="1433.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1433.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="1430.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="8730.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="8730.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1433.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="1436.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="9450.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="9450.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9450.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="9450.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="9450.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="9450.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9450.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="9447.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="8770.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="8770.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9450.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="9453.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="9485.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="9485.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8770.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="8770.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="9447.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="9450.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9485.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="9485.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="9453.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="9450.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8675.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="8675.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="9447.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="9450.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9450.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="9453.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="9502.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="9502.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="9520.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="9520.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9450.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="9447.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="8675.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="8675.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9520.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="9520.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="9488.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="9485.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8730.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="8730.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="8712.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="8712.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="8712.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="8712.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="8712.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="8712.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="8768.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="8768.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="8712.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="8712.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="9482.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="9485.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9485.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="9485.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="1503.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="1503.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1503.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="1503.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="791.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="788.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1468.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1468.0" y="106.0" curvePoint="false"/>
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
 <arcpath id="100" x="785.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="788.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="788.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="788.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="788.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
