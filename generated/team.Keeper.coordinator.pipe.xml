<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Keeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.Keeper.GKTask">
 <graphics><position x="460.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKTask</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.begin">
 <graphics><position x="460.0" y="140.0"/></graphics>
 <name><value>Keeper.GKTask.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.plan.done">
 <graphics><position x="460.0" y="220.0"/></graphics>
 <name><value>Keeper.plan.done</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.end">
 <graphics><position x="460.0" y="300.0"/></graphics>
 <name><value>Keeper.GKTask.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.after.loop">
 <graphics><position x="460.0" y="380.0"/></graphics>
 <name><value>Keeper.GKTask.after.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.loop">
 <graphics><position x="460.0" y="460.0"/></graphics>
 <name><value>Keeper.GKTask.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="460.0" y="540.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="140.0" y="300.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKDefend">
 <graphics><position x="540.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.begin">
 <graphics><position x="460.0" y="620.0"/></graphics>
 <name><value>Keeper.GKDefend.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.end">
 <graphics><position x="460.0" y="700.0"/></graphics>
 <name><value>Keeper.GKDefend.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.GKSeeBall.held">
 <graphics><position x="460.0" y="780.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="60.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.BallInterception">
 <graphics><position x="620.0" y="60.0"/></graphics>
 <name><value>task.Keeper.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.begin">
 <graphics><position x="460.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.end">
 <graphics><position x="460.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.loop">
 <graphics><position x="460.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="460.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="60.0" y="140.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="460.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.LeaveGoal">
 <graphics><position x="700.0" y="60.0"/></graphics>
 <name><value>task.Keeper.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.begin">
 <graphics><position x="460.0" y="1260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.end">
 <graphics><position x="460.0" y="1340.0"/></graphics>
 <name><value>Keeper.LeaveGoal.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.loop">
 <graphics><position x="460.0" y="1420.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="460.0" y="1500.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="140.0" y="220.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="300.0" y="60.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="460.0" y="1580.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="60.0" y="220.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="460.0" y="1660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="460.0" y="1740.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="300.0" y="140.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickBall.running">
 <graphics><position x="460.0" y="1820.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="460.0" y="1900.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="300.0" y="220.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CatchBall.running">
 <graphics><position x="460.0" y="1980.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="60.0" y="300.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="540.0" y="140.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="300.0" y="300.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running">
 <graphics><position x="540.0" y="220.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="140.0" y="140.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="540.0" y="300.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition">
 <graphics><position x="540.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="300.0" y="380.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running">
 <graphics><position x="540.0" y="460.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="60.0" y="380.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="540.0" y="540.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="540.0" y="620.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="140.0" y="380.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.GoTowardsTheBall">
 <graphics><position x="540.0" y="700.0"/></graphics>
 <name><value>Keeper.BallInterception.after.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="300.0" y="460.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.GoTowardsTheBall.running">
 <graphics><position x="540.0" y="780.0"/></graphics>
 <name><value>Keeper.BallInterception.GoTowardsTheBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.CatchBall.running">
 <graphics><position x="540.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInOffGoal.held">
 <graphics><position x="540.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="60.0" y="460.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition_2">
 <graphics><position x="540.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running_2">
 <graphics><position x="540.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="540.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="140.0" y="460.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="540.0" y="1260.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="140.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.Go2HomePosition.running">
 <graphics><position x="540.0" y="1340.0"/></graphics>
 <name><value>Keeper.GKDefend.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.GKHasBall.held">
 <graphics><position x="540.0" y="1420.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.DistributeBall2Teammates">
 <graphics><position x="780.0" y="60.0"/></graphics>
 <name><value>task.Keeper.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.begin">
 <graphics><position x="540.0" y="1500.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.end">
 <graphics><position x="540.0" y="1580.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.KickBall.running">
 <graphics><position x="540.0" y="1660.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="60.0" y="540.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="140.0" y="540.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKStop">
 <graphics><position x="860.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.begin">
 <graphics><position x="540.0" y="1740.0"/></graphics>
 <name><value>Keeper.GKStop.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.end">
 <graphics><position x="540.0" y="1820.0"/></graphics>
 <name><value>Keeper.GKStop.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="300.0" y="540.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.StopGK.running">
 <graphics><position x="540.0" y="1900.0"/></graphics>
 <name><value>Keeper.GKStop.StopGK.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="60.0" y="620.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Keeper.GKTask.when.NOT_GKHasBall">
 <graphics><position x="540.0" y="1980.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKDefend">
 <graphics><position x="620.0" y="140.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.GKSeeBall">
 <graphics><position x="620.0" y="220.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.call.BallInterception">
 <graphics><position x="620.0" y="300.0"/></graphics>
 <name><value>Keeper.GKDefend.call.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInPenaltyArea">
 <graphics><position x="620.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T0">
 <graphics><position x="620.0" y="460.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.call.LeaveGoal">
 <graphics><position x="620.0" y="540.0"/></graphics>
 <name><value>Keeper.BallInterception.call.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="620.0" y="620.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="620.0" y="700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="620.0" y="780.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.GKClose2Ball">
 <graphics><position x="620.0" y="860.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T1">
 <graphics><position x="620.0" y="940.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.KickBall">
 <graphics><position x="620.0" y="1020.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.KickBall">
 <graphics><position x="620.0" y="1100.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T2">
 <graphics><position x="620.0" y="1180.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CatchBall">
 <graphics><position x="620.0" y="1260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall">
 <graphics><position x="620.0" y="1340.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall_2">
 <graphics><position x="620.0" y="1420.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.exit">
 <graphics><position x="620.0" y="1500.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.again">
 <graphics><position x="620.0" y="1580.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.finish">
 <graphics><position x="620.0" y="1660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T1">
 <graphics><position x="620.0" y="1740.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine">
 <graphics><position x="620.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="620.0" y="1900.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.Back">
 <graphics><position x="620.0" y="1980.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition">
 <graphics><position x="700.0" y="140.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition">
 <graphics><position x="700.0" y="220.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="700.0" y="300.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="700.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInCloseGoal">
 <graphics><position x="700.0" y="460.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.GoTowardsTheBall">
 <graphics><position x="700.0" y="540.0"/></graphics>
 <name><value>Keeper.BallInterception.start.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="700.0" y="620.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.CatchBall">
 <graphics><position x="700.0" y="700.0"/></graphics>
 <name><value>Keeper.BallInterception.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall">
 <graphics><position x="700.0" y="780.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall_2">
 <graphics><position x="700.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInOffGoal">
 <graphics><position x="700.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition_2">
 <graphics><position x="700.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="700.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="700.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="700.0" y="1260.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.exit">
 <graphics><position x="700.0" y="1340.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.again">
 <graphics><position x="700.0" y="1420.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.finish">
 <graphics><position x="700.0" y="1500.0"/></graphics>
 <name><value>Keeper.BallInterception.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="700.0" y="1580.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.start.Go2HomePosition">
 <graphics><position x="700.0" y="1660.0"/></graphics>
 <name><value>Keeper.GKDefend.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.stop.Go2HomePosition">
 <graphics><position x="700.0" y="1740.0"/></graphics>
 <name><value>Keeper.GKDefend.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.finish">
 <graphics><position x="700.0" y="1820.0"/></graphics>
 <name><value>Keeper.GKDefend.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.when.GKHasBall">
 <graphics><position x="700.0" y="1900.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.DistributeBall2Teammates">
 <graphics><position x="700.0" y="1980.0"/></graphics>
 <name><value>Keeper.GKTask.call.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.start.KickBall">
 <graphics><position x="780.0" y="140.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="780.0" y="220.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.finish">
 <graphics><position x="780.0" y="300.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.exit">
 <graphics><position x="780.0" y="380.0"/></graphics>
 <name><value>Keeper.GKTask.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.again">
 <graphics><position x="780.0" y="460.0"/></graphics>
 <name><value>Keeper.GKTask.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKStop">
 <graphics><position x="780.0" y="540.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.start.StopGK">
 <graphics><position x="780.0" y="620.0"/></graphics>
 <name><value>Keeper.GKStop.start.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.stop.StopGK">
 <graphics><position x="780.0" y="700.0"/></graphics>
 <name><value>Keeper.GKStop.stop.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.finish">
 <graphics><position x="780.0" y="780.0"/></graphics>
 <name><value>Keeper.GKStop.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.finish">
 <graphics><position x="780.0" y="860.0"/></graphics>
 <name><value>Keeper.GKTask.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.NOT_GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKTask.when.NOT_GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to Keeper.GKTask.when.NOT_GKHasBall.held" source="Keeper.GKTask.when.NOT_GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.GKTask.when.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall.held to Keeper.GKTask.call.GKDefend" source="Keeper.GKTask.when.NOT_GKHasBall.held" target="Keeper.GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKDefend to task.Keeper.GKDefend" source="Keeper.GKTask.call.GKDefend" target="task.Keeper.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKDefend to Keeper.GKDefend.begin" source="Keeper.GKTask.call.GKDefend" target="Keeper.GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKDefend.when.GKSeeBall.held" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKSeeBall" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall.held to Keeper.GKDefend.call.BallInterception" source="Keeper.GKDefend.when.GKSeeBall.held" target="Keeper.GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.call.BallInterception to task.Keeper.BallInterception" source="Keeper.GKDefend.call.BallInterception" target="task.Keeper.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.call.BallInterception to Keeper.BallInterception.begin" source="Keeper.GKDefend.call.BallInterception" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInPenaltyArea" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea.held" source="Keeper.BallInterception.when.BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="Keeper.BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T0" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0 to Keeper.BallInterception.LeaveOrStay.T0.taken" source="Keeper.BallInterception.LeaveOrStay.T0" target="Keeper.BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0.taken to Keeper.BallInterception.call.LeaveGoal" source="Keeper.BallInterception.LeaveOrStay.T0.taken" target="Keeper.BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to task.Keeper.LeaveGoal" source="Keeper.BallInterception.call.LeaveGoal" target="task.Keeper.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to Keeper.LeaveGoal.begin" source="Keeper.BallInterception.call.LeaveGoal" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held to Keeper.LeaveGoal.start.CloseTheShotAngle" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" target="Keeper.LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to action.Keeper.CloseTheShotAngle" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to Keeper.LeaveGoal.CloseTheShotAngle.running" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="Keeper.LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="action.Keeper.CloseTheShotAngle" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CloseTheShotAngle.running to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.LeaveGoal.CloseTheShotAngle.running" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball.held" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T1" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1 to Keeper.LeaveGoal.KickOrCatch.T1.taken" source="Keeper.LeaveGoal.KickOrCatch.T1" target="Keeper.LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1.taken to Keeper.LeaveGoal.start.KickBall" source="Keeper.LeaveGoal.KickOrCatch.T1.taken" target="Keeper.LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.KickBall to action.Keeper.KickBall" source="Keeper.LeaveGoal.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.KickBall to Keeper.LeaveGoal.KickBall.running" source="Keeper.LeaveGoal.start.KickBall" target="Keeper.LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.KickBall to Keeper.LeaveGoal.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickBall.running to Keeper.LeaveGoal.stop.KickBall" source="Keeper.LeaveGoal.KickBall.running" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.KickBall" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.KickBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.KickBall" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T2" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2 to Keeper.LeaveGoal.KickOrCatch.T2.taken" source="Keeper.LeaveGoal.KickOrCatch.T2" target="Keeper.LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2.taken to Keeper.LeaveGoal.start.CatchBall" source="Keeper.LeaveGoal.KickOrCatch.T2.taken" target="Keeper.LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to action.Keeper.CatchBall" source="Keeper.LeaveGoal.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to Keeper.LeaveGoal.CatchBall.running" source="Keeper.LeaveGoal.start.CatchBall" target="Keeper.LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.GKHasBall" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall_2" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall_2" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.exit" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.loop.exit" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.LeaveGoal.end" source="Keeper.LeaveGoal.loop.exit" target="Keeper.LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.again" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.LeaveGoal.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.again to Keeper.LeaveGoal.begin" source="Keeper.LeaveGoal.loop.again" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.again to NOT_Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.end to Keeper.LeaveGoal.finish" source="Keeper.LeaveGoal.end" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.LeaveGoal to Keeper.LeaveGoal.finish" source="task.Keeper.LeaveGoal" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.finish to Keeper.BallInterception.loop" source="Keeper.LeaveGoal.finish" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T1" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1 to Keeper.BallInterception.LeaveOrStay.T1.taken" source="Keeper.BallInterception.LeaveOrStay.T1" target="Keeper.BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1.taken to Keeper.BallInterception.start.DefendOnGoalLine" source="Keeper.BallInterception.LeaveOrStay.T1.taken" target="Keeper.BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to Keeper.BallInterception.DefendOnGoalLine.running" source="Keeper.BallInterception.start.DefendOnGoalLine" target="Keeper.BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running to Keeper.BallInterception.stop.DefendOnGoalLine" source="Keeper.BallInterception.DefendOnGoalLine.running" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.Back" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back to Keeper.BallInterception.LeaveOrStay.Back.taken" source="Keeper.BallInterception.LeaveOrStay.Back" target="Keeper.BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back.taken to Keeper.BallInterception.start.Go2HomePosition" source="Keeper.BallInterception.LeaveOrStay.Back.taken" target="Keeper.BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to Keeper.BallInterception.Go2HomePosition.running" source="Keeper.BallInterception.start.Go2HomePosition" target="Keeper.BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.BallInterception.Go2HomePosition.running" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.BallInterception.after.Go2HomePosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition to Keeper.BallInterception.start.DefendOnGoalLine_2" source="Keeper.BallInterception.after.Go2HomePosition" target="Keeper.BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to Keeper.BallInterception.DefendOnGoalLine.running_2" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="Keeper.BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_2 to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="Keeper.BallInterception.DefendOnGoalLine.running_2" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInCloseGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal.held" source="Keeper.BallInterception.when.BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="Keeper.BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal.held to Keeper.BallInterception.start.GoTowardsTheBall" source="Keeper.BallInterception.when.BallInCloseGoal.held" target="Keeper.BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to action.Keeper.GoTowardsTheBall" source="Keeper.BallInterception.start.GoTowardsTheBall" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to Keeper.BallInterception.GoTowardsTheBall.running" source="Keeper.BallInterception.start.GoTowardsTheBall" target="Keeper.BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.BallInterception.stop.GoTowardsTheBall" source="action.Keeper.GoTowardsTheBall" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.GoTowardsTheBall.running to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.BallInterception.GoTowardsTheBall.running" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.BallInterception.after.GoTowardsTheBall" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.GoTowardsTheBall to Keeper.BallInterception.start.CatchBall" source="Keeper.BallInterception.after.GoTowardsTheBall" target="Keeper.BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.CatchBall to action.Keeper.CatchBall" source="Keeper.BallInterception.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.CatchBall to Keeper.BallInterception.CatchBall.running" source="Keeper.BallInterception.start.CatchBall" target="Keeper.BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.GKHasBall" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall_2" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.BallInterception.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInOffGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal.held" source="Keeper.BallInterception.when.BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to BallInOffGoal" source="Keeper.BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal.held to Keeper.BallInterception.start.Go2HomePosition_2" source="Keeper.BallInterception.when.BallInOffGoal.held" target="Keeper.BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition_2" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to Keeper.BallInterception.Go2HomePosition.running_2" source="Keeper.BallInterception.start.Go2HomePosition_2" target="Keeper.BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running_2 to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.BallInterception.Go2HomePosition.running_2" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.BallInterception.after.Go2HomePosition_2" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition_2 to Keeper.BallInterception.start.DefendOnGoalLine_3" source="Keeper.BallInterception.after.Go2HomePosition_2" target="Keeper.BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to Keeper.BallInterception.DefendOnGoalLine.running_3" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="Keeper.BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_3 to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="Keeper.BallInterception.DefendOnGoalLine.running_3" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.exit" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.loop.exit" source="Keeper.GKHasBall" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.BallInterception.end" source="Keeper.BallInterception.loop.exit" target="Keeper.BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.GKHasBall" source="Keeper.BallInterception.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.again" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallInterception.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.again to Keeper.BallInterception.begin" source="Keeper.BallInterception.loop.again" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.again to NOT_Keeper.GKHasBall" source="Keeper.BallInterception.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.end to Keeper.BallInterception.finish" source="Keeper.BallInterception.end" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.BallInterception to Keeper.BallInterception.finish" source="task.Keeper.BallInterception" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.finish to Keeper.GKDefend.end" source="Keeper.BallInterception.finish" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.NOT_GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall" source="NOT_Keeper.GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall.held" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to NOT_Keeper.GKSeeBall" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall.held to Keeper.GKDefend.start.Go2HomePosition" source="Keeper.GKDefend.when.NOT_GKSeeBall.held" target="Keeper.GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.GKDefend.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to Keeper.GKDefend.Go2HomePosition.running" source="Keeper.GKDefend.start.Go2HomePosition" target="Keeper.GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.GKDefend.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.Go2HomePosition.running to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKDefend.Go2HomePosition.running" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKDefend.end" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.end to Keeper.GKDefend.finish" source="Keeper.GKDefend.end" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKDefend to Keeper.GKDefend.finish" source="task.Keeper.GKDefend" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.finish to Keeper.GKTask.loop" source="Keeper.GKDefend.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.GKTask.when.GKHasBall" source="Keeper.GKHasBall" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKTask.when.GKHasBall.held" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKHasBall" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall.held to Keeper.GKTask.call.DistributeBall2Teammates" source="Keeper.GKTask.when.GKHasBall.held" target="Keeper.GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to task.Keeper.DistributeBall2Teammates" source="Keeper.GKTask.call.DistributeBall2Teammates" target="task.Keeper.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.begin" source="Keeper.GKTask.call.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.begin to Keeper.DistributeBall2Teammates.start.KickBall" source="Keeper.DistributeBall2Teammates.begin" target="Keeper.DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to action.Keeper.KickBall" source="Keeper.DistributeBall2Teammates.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to Keeper.DistributeBall2Teammates.KickBall.running" source="Keeper.DistributeBall2Teammates.start.KickBall" target="Keeper.DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.KickBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.KickBall.running to Keeper.DistributeBall2Teammates.stop.KickBall" source="Keeper.DistributeBall2Teammates.KickBall.running" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="NOT_Keeper.GKHasBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to Keeper.DistributeBall2Teammates.end" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="Keeper.DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to NOT_Keeper.GKHasBall" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.end to Keeper.DistributeBall2Teammates.finish" source="Keeper.DistributeBall2Teammates.end" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.finish" source="task.Keeper.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.finish to Keeper.GKTask.loop" source="Keeper.DistributeBall2Teammates.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.exit" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameOver to Keeper.GKTask.loop.exit" source="Keeper.GameOver" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GKTask.after.loop" source="Keeper.GKTask.loop.exit" target="Keeper.GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GameOver" source="Keeper.GKTask.loop.exit" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.again" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GameOver to Keeper.GKTask.loop.again" source="NOT_Keeper.GameOver" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.again to Keeper.GKTask.begin" source="Keeper.GKTask.loop.again" target="Keeper.GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.again to NOT_Keeper.GameOver" source="Keeper.GKTask.loop.again" target="NOT_Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.after.loop to Keeper.GKTask.call.GKStop" source="Keeper.GKTask.after.loop" target="Keeper.GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKStop to task.Keeper.GKStop" source="Keeper.GKTask.call.GKStop" target="task.Keeper.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKStop to Keeper.GKStop.begin" source="Keeper.GKTask.call.GKStop" target="Keeper.GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.begin to Keeper.GKStop.start.StopGK" source="Keeper.GKStop.begin" target="Keeper.GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.start.StopGK to action.Keeper.StopGK" source="Keeper.GKStop.start.StopGK" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.start.StopGK to Keeper.GKStop.StopGK.running" source="Keeper.GKStop.start.StopGK" target="Keeper.GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.StopGK to Keeper.GKStop.stop.StopGK" source="action.Keeper.StopGK" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.StopGK.running to Keeper.GKStop.stop.StopGK" source="Keeper.GKStop.StopGK.running" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStopped to Keeper.GKStop.stop.StopGK" source="Keeper.GKStopped" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStop.end" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStopped" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.end to Keeper.GKStop.finish" source="Keeper.GKStop.end" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKStop to Keeper.GKStop.finish" source="task.Keeper.GKStop" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.finish to Keeper.GKTask.end" source="Keeper.GKStop.finish" target="Keeper.GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.end to Keeper.GKTask.finish" source="Keeper.GKTask.end" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKTask to Keeper.GKTask.finish" source="task.Keeper.GKTask" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.finish to Keeper.plan.done" source="Keeper.GKTask.finish" target="Keeper.plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
